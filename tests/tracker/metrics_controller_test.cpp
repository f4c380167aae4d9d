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
  for (int i = 0; i < n; ++i) {  // RK4 on (z_dot) with the inputs held
    auto f = [&](const Eigen::Vector2d& v) { return observer_derivative(g, v, e, ff, d); };
    Eigen::Vector2d k1 = f(z), k2 = f(z + h / 2 * k1), k3 = f(z + h / 2 * k2), k4 = f(z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  Eigen::Vector2d exact = discretise_observer(g, period).step(g, z0, e, ff, d);
  EXPECT_LT((exact - z).norm(), 1e-12);
}

}  // namespace
}  // namespace yieldtrack
