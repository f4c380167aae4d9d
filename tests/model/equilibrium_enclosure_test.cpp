// The proven D* range over an uncertainty box against D* computed
// independently: Simpson's rule on the Lotka-Sharpe integral with the
// cumulative mortality in closed form, and bisection in D, at 1000 random
// plants of the box, at its corners and along its edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "input_error.h"
#include "paper_model.h"
#include <yieldtrack/model/equilibrium_enclosure.h>

namespace yieldtrack {
namespace {

using testing::formula_spec;

// int_0^A k(a) exp(-D a - M(a)) da by composite Simpson (n even).
double simpson_lotka_sharpe(const std::function<double(double)>& k,
                            const std::function<double(double)>& M, double A, double D) {
  const int n = 300;
  const double h = A / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double a = i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * k(a) * std::exp(-D * a - M(a));
  }
  return sum * h / 3;
}

// The root of the integral = 1 by bisection on [-2, 5].
double bisect_dilution(const std::function<double(double)>& k,
                       const std::function<double(double)>& M, double A) {
  double lo = -2, hi = 5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (simpson_lotka_sharpe(k, M, A, mid) > 1 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double d) { lo = std::min(lo, d), hi = std::max(hi, d); }
};

// D* at the corners, at 100 equally spaced points of each edge (an extremum
// of a monotone constant's D* lies on an edge) and at 1000 random points of
// [x0, x1] x [y0, y1].
Range sampled_range(const std::function<double(double, double)>& dstar, double x0, double x1,
                    double y0, double y1) {
  Range r;
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0, x = x0 + s * (x1 - x0), y = y0 + s * (y1 - y0);
    for (double d : {dstar(x, y0), dstar(x, y1), dstar(x0, y), dstar(x1, y)}) r.add(d);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  for (int i = 0; i < 1000; ++i) {
    const double x = ux(rng), y = uy(rng);
    r.add(dstar(x, y));
  }
  return r;
}

Uncertainty box(std::map<std::string, UncertainInterval> constants) {
  Uncertainty u;
  u.constants = std::move(constants);
  return u;
}

// mu = 0.1 + m1 a, k = k0 a (2 - a) on [0, 2]: D* increases with k0 and
// decreases with m1, so the range is at two corners.
ModelSpec linear_mortality_spec() {
  ModelSpec spec = testing::paper_spec(false);
  spec.mortality = formula_spec("0.1 + m1*a", "mortality");
  spec.constants = {{"m1", 0.1}, {"k0", 2.0}};
  spec.dilution_min = 0.3;
  return spec;
}

TEST(EquilibriumEnclosure, ContainsIndependentDStarAndIsTightOnTwoConstants) {
  const AgeModel model = build_model(linear_mortality_spec());
  const EquilibriumEnclosure e =
      enclose_equilibrium(model, box({{"k0", {1.9, 2.1}}, {"m1", {0.08, 0.12}}}));
  const Range r = sampled_range(
      [](double k0, double m1) {
        return bisect_dilution([&](double a) { return k0 * a * (2 - a); },
                               [&](double a) { return 0.1 * a + 0.5 * m1 * a * a; }, 2.0);
      },
      1.9, 2.1, 0.08, 0.12);
  EXPECT_TRUE(e.taylor);
  EXPECT_TRUE(e.within_tolerance);
  EXPECT_LE(e.lo, r.lo);
  EXPECT_GE(e.hi, r.hi);
  EXPECT_LE((e.hi - e.lo) - (r.hi - r.lo), 1e-3);
  EXPECT_GT(r.hi - r.lo, 0.05);           // a box that matters
  EXPECT_NEAR(e.sampled_hi, r.hi, 1e-9);  // at the corner k0 = 2.1, m1 = 0.08
  EXPECT_EQ(e.argmax.at("k0"), 2.1);
  EXPECT_EQ(e.argmax.at("m1"), 0.08);
}

// k = k0 exp(-(a - c)^2 / 0.3) on [0, 3], mu = 0.1: moving the kernel's peak
// c into the age axis first adds births, then delays them, so D* has an
// interior maximum in c (corner values miss it).
TEST(EquilibriumEnclosure, FindsInteriorMaximumOfAShapeConstant) {
  ModelSpec spec = testing::paper_spec(false);
  spec.age_max = 3;
  spec.mortality = formula_spec("0.1", "mortality");
  spec.birth_kernel = formula_spec("k0*exp(-(a-c)^2/0.3)", "birth_kernel");
  spec.constants = {{"c", 0.3}, {"k0", 2.0}};
  spec.dilution_min = 0.0, spec.dilution_max = 6.0;
  const AgeModel model = build_model(spec);
  const EquilibriumEnclosure e =
      enclose_equilibrium(model, box({{"c", {0.2, 0.8}}, {"k0", {1.95, 2.05}}}));
  auto dstar = [](double c, double k0) {
    return bisect_dilution([&](double a) { return k0 * std::exp(-(a - c) * (a - c) / 0.3); },
                           [](double a) { return 0.1 * a; }, 3.0);
  };
  const Range r = sampled_range(dstar, 0.2, 0.8, 1.95, 2.05);
  const double corners = std::max({dstar(0.2, 2.05), dstar(0.8, 2.05)});
  EXPECT_GT(r.hi, corners + 0.01);  // the maximum is inside
  EXPECT_LE(e.lo, r.lo);
  EXPECT_GE(e.hi, r.hi);
  EXPECT_LE((e.hi - e.lo) - (r.hi - r.lo), 1e-3);
}

TEST(EquilibriumEnclosure, RefusesABoxWithAPlantOutsideB1) {
  const AgeModel model = build_model(linear_mortality_spec());
  // k0 = 4 gives D* > D_max = 1.5.
  const InputError e = testing::input_error([&] {
    enclose_equilibrium(model, box({{"k0", {1.9, 4.0}}, {"m1", {0.08, 0.12}}}));
  });
  EXPECT_EQ(e.field(), "uncertainty.constants.k0");
  EXPECT_NE(e.rule().find("k0 = 4 (its upper end)"), std::string::npos) << e.rule();
  EXPECT_NE(e.rule().find(">= D_max = 1.5"), std::string::npos) << e.rule();
}

TEST(EquilibriumEnclosure, RefusesABoxWithAPlantBreakingA1) {
  const AgeModel model = build_model(linear_mortality_spec());
  // m1 = -0.2 makes mu = 0.1 - 0.2 a negative for a > 0.5.
  const InputError e = testing::input_error([&] {
    enclose_equilibrium(model, box({{"m1", {-0.2, 0.12}}}));
  });
  EXPECT_EQ(e.field(), "uncertainty.constants.m1");
  EXPECT_NE(e.rule().find("m1 = -0.2 (its lower end)"), std::string::npos) << e.rule();
  EXPECT_NE(e.rule().find("A1"), std::string::npos) << e.rule();
}

TEST(Uncertainty, RefusesIntervalsThatDoNotFitTheModel) {
  const AgeModel model = build_model(linear_mortality_spec());
  const InputError outside = testing::input_error([&] {
    validate(box({{"k0", {2.05, 2.1}}}), model);
  });
  EXPECT_EQ(outside.field(), "uncertainty.constants.k0");
  EXPECT_NE(outside.rule().find("k0 = 2"), std::string::npos) << outside.rule();
  const InputError unused = testing::input_error([&] {
    validate(box({{"mu", {0.0, 1.0}}}), model);
  });
  EXPECT_NE(unused.rule().find("use k0, m1"), std::string::npos) << unused.rule();
  EXPECT_EQ(testing::error_field_of([&] {
              validate(box({{"k0", {2.1, 1.9}}}), model);
            }),
            "uncertainty.constants.k0");
  const AgeModel calibrated = build_model(testing::paper_spec(true));
  const InputError fixed = testing::input_error([&] {
    validate(box({{"k0", {1.9, 2.1}}}), calibrated);
  });
  EXPECT_NE(fixed.rule().find("calibrated"), std::string::npos) << fixed.rule();
}

TEST(Uncertainty, ModelAtReplacesOnlyTheNamedConstants) {
  const AgeModel model = build_model(linear_mortality_spec());
  const AgeModel plant = model_at(model, {{"k0", 3.0}});
  EXPECT_DOUBLE_EQ(plant.birth_kernel(0.5), 3.0 * 0.5 * 1.5);
  EXPECT_DOUBLE_EQ(plant.mortality(1.0), 0.2);
  EXPECT_EQ(box_vertices(box({{"k0", {1.9, 2.1}}, {"m1", {0.1, 0.1}}})).size(), 2u);
}

}  // namespace
}  // namespace yieldtrack
