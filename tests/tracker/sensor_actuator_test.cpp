// Noisy, late sensors and a slew-limited pump in the loop.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "tests/tracker/paper_example.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/closed_loop.h>

namespace yieldtrack {
namespace {

using testing::kBounds;

using Loop = testing::PaperLoop;

ControllerOptions sampled(double period) {
  ControllerOptions c;
  c.sample_period = period;
  return c;
}

TEST(Sensor, NoiseSequenceIsStandardNormal) {
  NoiseSequence noise(7);
  const int n = 200000;
  double sum = 0, squares = 0, beyond_two = 0;
  for (int i = 0; i < n; ++i) {
    double x = noise.next();
    sum += x;
    squares += x * x;
    beyond_two += std::abs(x) > 2;
  }
  double mean = sum / n, variance = squares / n - mean * mean;
  EXPECT_LT(std::abs(mean), 5 / std::sqrt(n));
  EXPECT_NEAR(variance, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(beyond_two / n, std::erfc(2 / std::sqrt(2.0)), 0.003);  // P(|X| > 2) = 0.0455
}

TEST(Sensor, NoisyRunIsReproducibleFromTheSeedAndStillTracks) {
  Loop l;
  PolynomialTransitionReference ref(1, 3, 5);
  CharacteristicsPlant plant(l.eq, l.x0, 20);
  ClosedLoopOptions options{20, 0.01, 1e-10};
  options.measurement.relative_sd = 0.02;
  options.measurement.seed = 1;
  ControllerOptions c = sampled(0.05);
  ClosedLoopResult a = simulate_closed_loop(plant, ref, c, kBounds, options);
  ClosedLoopResult b = simulate_closed_loop(plant, ref, c, kBounds, options);
  options.measurement.seed = 2;
  ClosedLoopResult other = simulate_closed_loop(plant, ref, c, kBounds, options);
  EXPECT_EQ(a.y, b.y);
  EXPECT_NE(a.y, other.y);
  // The truth stays near the reference: the loop filters the 2 % noise.
  double tail = 0;
  for (std::size_t i = a.t.size() / 2; i < a.t.size(); ++i)
    tail = std::max(tail, std::abs(a.log_error[i]));
  EXPECT_LT(tail, 0.03);
  EXPECT_GT(tail, 1e-4);  // and the noise is really there
}

TEST(Sensor, NoiseNeedsSampledData) {
  Loop l;
  ConstantReference ref(1.0);
  CharacteristicsPlant plant(l.eq, l.x0, 2);
  ClosedLoopOptions options{2, 0.01, 1e-10};
  options.measurement.relative_sd = 0.02;
  EXPECT_THROW(simulate_closed_loop(plant, ref, ControllerOptions{}, kBounds, options), InputError);
}

// The linearised loop about y = y_ref = 1 with a measurement delay tau:
//   s^2 (s + l1) + e^{-s tau} (gamma s (s + l1) + l2 (s + gamma)) = 0.
// The smallest tau with a root s = i omega is the critical delay.
double critical_delay(const ControllerGains& g) {
  using C = std::complex<double>;
  auto p = [&](double w) {
    C s(0, w);
    return s * s * (s + g.l1);
  };
  auto q = [&](double w) {
    C s(0, w);
    return g.gamma * s * (s + g.l1) + g.l2 * (s + g.gamma);
  };
  double lo = 1e-3, hi = 100;  // |p| - |q| changes sign once
  for (int i = 0; i < 200; ++i) {
    double mid = std::sqrt(lo * hi);
    (std::abs(p(mid)) < std::abs(q(mid)) ? lo : hi) = mid;
  }
  double phase = -std::arg(-p(lo) / q(lo));  // e^{-i w tau} = -p / q
  if (phase <= 0) phase += 2 * std::numbers::pi;
  return phase / lo;
}

double tail_max(const ClosedLoopResult& r, double from) {
  double m = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= from) m = std::max(m, std::abs(r.log_error[i]));
  return m;
}

TEST(Sensor, DelayBeyondTheCriticalDelayShowsAsInstability) {
  Loop l;
  ConstantReference ref(1.0);
  AgeFunction x0 = AgeFunction::callable([&](double a) { return 1.02 * l.eq.profile(a); }, "x0");
  CharacteristicsPlant plant(l.eq, x0, 60);
  ControllerOptions c;
  c.observer_initial = {0.0, l.eq.dilution()};
  double tau = critical_delay(c.gains);
  std::printf("critical delay of the paper's gains: %.4f\n", tau);
  ClosedLoopOptions options{60, 0.02, 1e-10};
  options.measurement.delay = 0.8 * tau;
  ClosedLoopResult stable = simulate_closed_loop(plant, ref, c, kBounds, options);
  options.measurement.delay = 1.2 * tau;
  ClosedLoopResult unstable = simulate_closed_loop(plant, ref, c, kBounds, options);
  double e0 = std::abs(stable.log_error.front());
  EXPECT_LT(tail_max(stable, 50), 1e-2 * e0);
  EXPECT_GT(tail_max(unstable, 50), e0);
}

TEST(Actuator, SlewLimitBoundsTheRateOfTheAppliedDilution) {
  Loop l;
  PolynomialTransitionReference ref(1, 3, 5);
  CharacteristicsPlant plant(l.eq, l.x0, 30);
  ClosedLoopOptions options{30, 0.01, 1e-10};
  auto max_rate = [](const ClosedLoopResult& r) {
    double m = 0;
    for (std::size_t i = 1; i < r.t.size(); ++i)
      m = std::max(m, std::abs(r.dilution[i] - r.dilution[i - 1]) / (r.t[i] - r.t[i - 1]));
    return m;
  };
  ClosedLoopResult ideal = simulate_closed_loop(plant, ref, ControllerOptions{}, kBounds, options);
  const double slew = 0.5;
  options.actuator.slew = slew;
  ClosedLoopResult slewed = simulate_closed_loop(plant, ref, ControllerOptions{}, kBounds, options);
  std::printf("max |dD/dt|: ideal pump %.4f, slew-limited %.6f (limit %.2f); final |e| %.2e\n",
              max_rate(ideal), max_rate(slewed), slew, std::abs(slewed.log_error.back()));
  EXPECT_GT(max_rate(ideal), 2 * slew);
  // On the output grid (the dense output of the pump state rounds the corners).
  EXPECT_LE(max_rate(slewed), slew * (1 + 1e-3));
  EXPECT_LT(std::abs(slewed.log_error.back()), 1e-3);
}

TEST(Actuator, RejectsANonPositiveSlew) {
  Loop l;
  ConstantReference ref(1.0);
  CharacteristicsPlant plant(l.eq, l.x0, 2);
  ClosedLoopOptions options{2, 0.01, 1e-10};
  options.actuator.slew = -1;
  EXPECT_THROW(simulate_closed_loop(plant, ref, ControllerOptions{}, kBounds, options), InputError);
}

}  // namespace
}  // namespace yieldtrack
