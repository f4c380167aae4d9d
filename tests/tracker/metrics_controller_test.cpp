// Metrics on synthetic series with known answers; the controller law and its
// exact ZOH discretisation against a fine integration of (z_dot).
#include <gtest/gtest.h>

#include <cmath>

#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/metrics.h>

namespace yieldtrack {
namespace {

ClosedLoopResult synthetic(double rate) {
  ClosedLoopResult r;
  for (int i = 0; i <= 2000; ++i) {
    double t = 0.01 * i, e = 0.4 * std::exp(-rate * t);
    r.t.push_back(t);
    r.log_error.push_back(e);
    r.y_ref.push_back(2.0);
    r.y.push_back(2.0 * std::exp(e));
    r.dilution.push_back(t < 1.0 ? 0.5 : 1.0);
  }
  return r;
}

TEST(Metrics, KnownDecayRateSettlingAndSaturation) {
  const double rate = 0.7;
  TrackingMetrics m = compute_metrics(synthetic(rate), {0.5, 1.5});
  ASSERT_TRUE(m.decay_rate.has_value());
  EXPECT_NEAR(*m.decay_rate, rate, 1e-9);
  // |y/y_ref - 1| = exp(0.4 e^{-rt}) - 1 <= 0.01  <=>  t >= ln(0.4 / ln 1.01) / r.
  ASSERT_TRUE(m.settling_time.has_value());
  double exact = std::log(0.4 / std::log(1.01)) / rate;
  EXPECT_NEAR(*m.settling_time, exact, 0.01);
  EXPECT_NEAR(m.saturation_fraction, 1.0 / 20.0, 1e-9);
  // int_0^20 0.16 e^{-2 r t} dt, trapezoid error O(dt^2).
  EXPECT_NEAR(m.integral_squared_log_error, 0.16 / (2 * rate) * (1 - std::exp(-28.0)), 1e-5);
  ASSERT_EQ(m.max_abs_log_error_after.size(), 4u);
  EXPECT_NEAR(m.max_abs_log_error_after[1].second, 0.4 * std::exp(-rate * 5), 1e-12);
}

TEST(Metrics, NoiseFloorIsLeftOutOfTheFit) {
  ClosedLoopResult r = synthetic(2.0);  // reaches 1e-17 by t = 20
  TrackingMetrics m = compute_metrics(r, {0.5, 1.5});
  ASSERT_TRUE(m.decay_rate.has_value());
  EXPECT_NEAR(*m.decay_rate, 2.0, 1e-6);
  EXPECT_LT(m.decay_fit_end, 20.0);
}

// e = 0.3 e^{-r t} cos(w t) + noise of amplitude `noise` (deterministic, non-decaying).
ClosedLoopResult oscillating(double rate, double omega, double noise, double plateau = 0) {
  ClosedLoopResult r = synthetic(rate);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    double t = r.t[i];
    r.log_error[i] = 0.3 * std::exp(-rate * t) * std::cos(omega * t) +
                     noise * std::sin(1e3 * t * t) + plateau * (1 + 0.5 * std::sin(7 * t));
    r.y[i] = r.y_ref[i] * std::exp(r.log_error[i]);
  }
  return r;
}

TEST(Metrics, EnvelopeOfAnOscillatingErrorAboveTheNoise) {
  // A straight fit of ln|e| through the zeros of cos would be meaningless; the
  // envelope's peaks decay at the rate. Rough noise of 1e-7 must be left out:
  // the signal reaches it at t = ln(0.3 / 1e-7) / 0.75 = 19.9; the window ends before.
  for (double omega : {2.0, 4.41}) {
    TrackingMetrics m = compute_metrics(oscillating(0.75, omega, 1e-7), {0.5, 1.5});
    ASSERT_TRUE(m.decay_rate.has_value()) << omega;
    EXPECT_NEAR(*m.decay_rate, 0.75, 0.0075) << omega;
    EXPECT_LT(m.decay_fit_end, 18.5) << "the window stops above the noise";
    EXPECT_GT(m.decay_fit_end, 14.0) << "the window reaches down to the noise";
  }
  // the noise floor is the plants': below it the fit would see a plateau
  ClosedLoopResult fast = oscillating(2.0, 2.0, 1e-10);
  TrackingMetrics m = compute_metrics(fast, {0.5, 1.5});
  ASSERT_TRUE(m.decay_rate.has_value());
  EXPECT_NEAR(*m.decay_rate, 2.0, 0.02);
}

TEST(Metrics, NoDecayRateWithoutSignal) {
  // a persistent error (as with a noisy sensor): the envelope falls by far less than a decade
  TrackingMetrics m = compute_metrics(oscillating(0.75, 2.0, 0, 0.02), {0.5, 1.5});
  EXPECT_FALSE(m.decay_rate.has_value());
  // an error that is all below the noise floor
  ClosedLoopResult flat = oscillating(0, 1.0, 0);
  for (double& e : flat.log_error) e *= 1e-10;
  EXPECT_FALSE(compute_metrics(flat, {0.5, 1.5}).decay_rate.has_value());
  // the fit starts after the last saturation: D at its bound until t = 19.9 leaves too little
  ClosedLoopResult late = oscillating(0.75, 2.0, 0);
  for (std::size_t i = 0; i < late.t.size(); ++i) late.dilution[i] = late.t[i] < 19.9 ? 1.5 : 1.0;
  EXPECT_FALSE(compute_metrics(late, {0.5, 1.5}).decay_rate.has_value());
}

TEST(Controller, LawSaturatesAndUsesTheFeedforward) {
  ControllerGains g{2, 4, 8};
  DilutionBounds b{0.5, 1.5};
  RampReference ramp(0.3, 0.75);
  EXPECT_DOUBLE_EQ(feedforward(ramp, 0), -2.5);
  EXPECT_DOUBLE_EQ(dilution_command(g, b, -2.5, 0.5, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(dilution_command(g, b, 0.1, 1.0, 0.1), 1.3);
  EXPECT_DOUBLE_EQ(dilution_command(g, b, 0.1, 1.0, 1.0), 1.5);
}

TEST(Controller, DiscreteObserverMatchesFineIntegration) {
  ControllerGains g{2, 4, 8};
  const double period = 0.2, e = 0.3, ff = -0.1, d = 0.9;
  Eigen::Vector2d z0(0.1, 0.5), z = z0;
  const int n = 20000;
  const double h = period / n;
  // RK4 on (z_dot) written out from the paper, the inputs held:
  //   z1' = -l1 z1 + z2 + l1 e + D_FF - D,  z2' = -l2 z1 + l2 e.
  auto f = [&](const Eigen::Vector2d& v) {
    return Eigen::Vector2d(-g.l1 * v(0) + v(1) + g.l1 * e + ff - d, -g.l2 * v(0) + g.l2 * e);
  };
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d k1 = f(z), k2 = f(z + h / 2 * k1), k3 = f(z + h / 2 * k2), k4 = f(z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  Eigen::Vector2d exact = discretise_observer(g, period).step(g, z0, e, ff, d);
  EXPECT_LT((exact - z).norm(), 1e-12);
}

}  // namespace
}  // namespace yieldtrack
