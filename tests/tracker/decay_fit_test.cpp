// The envelope decay fit on series with known rates: an oscillating decay that
// ends on a smooth floor (what an adaptive solver's dense output leaves), a
// decay cut at the start, and series with too little signal for a number.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <yieldtrack/tracker/decay_fit.h>

namespace yieldtrack {
namespace {

struct Series {
  std::vector<double> t, v;
};

// v = e^{-r t} cos(w t) + floor * sin(0.9 t + 0.3): the floor varies slowly,
// so its second differences on the 0.01 grid are 1e4 times smaller than it is.
Series decay_onto_smooth_floor(double rate, double omega, double floor, double horizon = 20) {
  Series s;
  for (int i = 0; 0.01 * i <= horizon + 1e-12; ++i) {
    double t = 0.01 * i;
    s.t.push_back(t);
    s.v.push_back(std::exp(-rate * t) * std::cos(omega * t) + floor * std::sin(0.9 * t + 0.3));
  }
  return s;
}

TEST(DecayFit, SmoothFloorIsLeftOutOfTheFit) {
  // e^{-2 t} meets the floor 1e-12 at t = 13.8; fitting the plateau would give
  // a rate near 1 (what the fit reported before it read the floor's size).
  for (double omega : {0.0, 2.0}) {
    Series s = decay_onto_smooth_floor(2.0, omega, 1e-12);
    DecayFit fit = fit_decay(s.t, s.v, 0);
    ASSERT_TRUE(fit.rate.has_value()) << omega;
    EXPECT_NEAR(*fit.rate, 2.0, 0.02) << omega;
    EXPECT_LT(fit.end, 13.8 - std::log(10.0) / 2) << "the window ends a decade above the floor";
    EXPECT_GT(fit.end, 9.0) << "and reaches down towards it";
  }
}

TEST(DecayFit, RunStillDecayingAtItsEndLosesOnlyItsTail) {
  Series s = decay_onto_smooth_floor(0.9, 3.0, 0.0);  // no floor: e^{-18} at t = 20
  DecayFit fit = fit_decay(s.t, s.v, 0);
  ASSERT_TRUE(fit.rate.has_value());
  EXPECT_NEAR(*fit.rate, 0.9, 0.009);
  EXPECT_GT(fit.end, 14.0);
}

TEST(DecayFit, NothingBeforeFitFromIsFitted) {
  // a fast transient e^{-6 t} on [0, 3], then e^{-0.5 t}: fitted from t = 3 on
  Series s;
  for (int i = 0; i <= 3000; ++i) {
    double t = 0.01 * i;
    s.t.push_back(t);
    s.v.push_back(t < 3 ? std::exp(-6 * t) * std::exp(16.5) : std::exp(-0.5 * t));
  }
  DecayFit fit = fit_decay(s.t, s.v, 3.0);
  ASSERT_TRUE(fit.rate.has_value());
  EXPECT_NEAR(*fit.rate, 0.5, 1e-6);
  EXPECT_GE(fit.start, 3.0);
}

TEST(DecayFit, TooLittleSignalGivesNoRate) {
  Series flat = decay_onto_smooth_floor(0.0, 0.0, 0.0);  // v = 1
  EXPECT_FALSE(fit_decay(flat.t, flat.v, 0).rate.has_value());
  Series slow = decay_onto_smooth_floor(0.05, 0.0, 0.0);  // one decade would need t = 46
  EXPECT_FALSE(fit_decay(slow.t, slow.v, 0).rate.has_value());
  Series noise = decay_onto_smooth_floor(50.0, 0.0, 1e-3);  // at the floor from t = 0.15
  EXPECT_FALSE(fit_decay(noise.t, noise.v, 1.0).rate.has_value());
  EXPECT_FALSE(fit_decay({0, 1}, {1, 0.1}, 0).rate.has_value());  // too short
}

}  // namespace
}  // namespace yieldtrack
