// What check_validity proves and what it only checks (model/validity.h), and
// the checks of formula references (model/formula_reference.h), against
// closed forms: v' = 0.002 t for y = exp(0.001 t^2) reaches the limit 0.5 at
// t = 250; d/dt (1 + 0.5 sin t) = 0.5 cos t.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>
#include <utility>

#include "input_error.h"
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/bspline_reference.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/formula_reference.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/validity.h>

namespace yieldtrack {
namespace {

// D* = 1, D in [0.5, 1.5]: the class is -0.5 < v' < 0.5.
ValidityReport paper_check(const YieldReference& r, const ValidityOptions& o = {}) {
  return check_validity(r, 1.0, 0.5, 1.5, o);
}

ReferenceTail unbounded() { return {ReferenceTail::Kind::kUnbounded, 0.0}; }

using testing::input_error;

// The exact range of the polynomial transition (roots of y'' y - y'^2) against
// a search that knows nothing of them: v' on a grid of 200,001 points, the best
// point refined by golden sections. Rising and falling transitions.
TEST(ValidityProof, TransitionExactRangeMatchesADenseSearch) {
  for (auto [from, to, duration] : {std::tuple{1.0, 3.0, 5.0},
                                    {3.0, 1.0, 5.0},
                                    {0.2, 9.0, 2.0},
                                    {5.0, 0.05, 30.0},
                                    {2.0, 2.0, 1.0}}) {
    const PolynomialTransitionReference y(from, to, duration);
    const auto v = [&](double t) { return y.derivative(t) / y.value(t); };
    const double sign = to >= from ? 1.0 : -1.0;
    const auto g = [&](double t) { return sign * v(t); };  // the extremum is a maximum of g
    int best = 0;
    const int n = 200000;
    for (int i = 1; i <= n; ++i)
      if (g(duration * i / n) > g(duration * best / n)) best = i;
    double a = duration * std::max(best - 1, 0) / n, b = duration * std::min(best + 1, n) / n;
    for (int k = 0; k < 100; ++k) {
      const double m1 = b - 0.618033988749895 * (b - a), m2 = a + 0.618033988749895 * (b - a);
      if (g(m1) < g(m2)) {
        a = m1;
      } else {
        b = m2;
      }
    }
    const double extreme = v(0.5 * (a + b));
    const auto [lo, hi] = *y.exact_log_derivative_range();
    EXPECT_NEAR(sign > 0 ? hi : lo, extreme, 1e-13 * (1 + std::abs(extreme)));
    EXPECT_EQ(sign > 0 ? lo : hi, 0.0);  // v' = 0 at both ends and after the duration
  }
}

TEST(ValidityProof, UnboundedFormulaIsNotProvenOnItsWindow) {
  const ReferencePtr y =
      make_formula_reference("exp(0.001*t^2)", "0.002*t*exp(0.001*t^2)", {}, unbounded());
  const ValidityReport r = paper_check(*y);
  EXPECT_TRUE(r.violations.empty());  // v' <= 0.2 on [0, 100]
  EXPECT_FALSE(r.in_class);
  EXPECT_FALSE(r.proven);
  EXPECT_EQ(r.checked_window.first, 0.0);
  EXPECT_EQ(r.checked_window.second, 100.0);
  EXPECT_NE(r.reason.find("not proven"), std::string::npos) << r.reason;
  EXPECT_NE(r.message.find("NOT PROVEN"), std::string::npos) << r.message;
}

TEST(ValidityProof, AWiderWindowFindsTheExitAtT250) {
  const ReferencePtr y =
      make_formula_reference("exp(0.001*t^2)", "", {}, unbounded(), "reference", 400.0);
  ValidityOptions o;
  o.horizon_for_unbounded = 400;
  const ValidityReport r = paper_check(*y, o);
  EXPECT_FALSE(r.in_class);
  EXPECT_TRUE(r.proven);  // a violation is a fact
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_NEAR(r.violations[0].first, 250.0, 1e-6);
  EXPECT_TRUE(std::isinf(r.violations[0].second));
}

// A bump 2e-6 wide between the samples: y = 1 + 0.5 exp(-u^2), u = (t - 3.3) / 1e-6,
// v' = -1e6 u e^{-u^2} / (1 + 0.5 e^{-u^2}), of size 3e5 near u = +-0.7, far outside the
// limits 0.5. The periodic variant is periodic by construction (sin of pi (t - 3.3) / 10).
const char* const kBump = "1 + 0.5*exp(-((t-3.3)/1e-6)^2)";
const char* const kPeriodicBump = "1 + 0.5*exp(-(10*sin(pi*(t-3.3)/10)/(pi*1e-6))^2)";

// sup |v'| of the bump from its closed form on a grid of 200,001 points of u in [-5, 5].
double bump_peak() {
  double peak = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double u = -5 + 10.0 * i / 200000, e = std::exp(-u * u);
    peak = std::max(peak, std::abs(-1e6 * u * e / (1 + 0.5 * e)));
  }
  return peak;
}

TEST(ValidityProof, TheTailProofFailsOnABumpBetweenTheSamples) {
  const double peak = bump_peak();
  EXPECT_GT(peak, 3e5);
  for (const auto& [formula, tail] :
       {std::pair{kBump, ReferenceTail{ReferenceTail::Kind::kConstantAfter, 10.0}},
        std::pair{kPeriodicBump, ReferenceTail{ReferenceTail::Kind::kPeriodic, 10.0}}}) {
    const ReferencePtr y = make_formula_reference(formula, "", {}, tail);
    // The samples alone (every 5e-4, one of them at the bump's centre where v' = 0) miss it.
    double sampled = 0;
    for (int i = 0; i <= 20000; ++i)
      sampled = std::max(sampled, std::abs(y->log_derivative(10.0 * i / 20000)));
    EXPECT_LT(sampled, 0.5) << formula;
    const ValidityReport r = paper_check(*y);
    EXPECT_FALSE(r.in_class) << r.message;
    EXPECT_TRUE(r.proven) << r.message;  // a violation is a fact
    ASSERT_FALSE(r.violations.empty()) << r.message;
    // |v'| >= 0.5 for |u| <= 3.99 (1e6 |u| e^{-u^2} / (1 + 0.5 e^{-u^2}) = 0.5 there).
    EXPECT_NEAR(r.violations.front().first, 3.3, 4e-6 + 1e-8);
    EXPECT_NEAR(r.violations.back().second, 3.3, 4e-6 + 1e-8);
    // Both ends of the bracket are proven: they hold the closed form's peak.
    EXPECT_LE(r.sup_bracket.first, peak * (1 + 1e-6)) << formula;
    EXPECT_GE(r.sup_bracket.second, peak) << formula;
    EXPECT_LE(r.inf_bracket.first, -peak) << formula;
    EXPECT_NEAR(r.sup_ratio, peak, 1e-6 * peak);
    EXPECT_NE(r.method.find("interval branch and bound on the formula tree"), std::string::npos);
  }
}

// y = 2 + 0.5 sin(2 pi t / 10): v' = 0.1 pi cos(th) / (2 + 0.5 sin th), th = 2 pi t / 10,
// extreme where sin th = -1/4: |v'| <= 0.1 pi (sqrt(15) / 4) / (15 / 8) = 0.2 pi / sqrt(15).
TEST(ValidityProof, ABenignPeriodicFormulaIsProvenWithTheClosedFormBounds) {
  const ReferencePtr y = make_formula_reference("2 + 0.5*sin(2*pi*t/10)", "", {},
                                                {ReferenceTail::Kind::kPeriodic, 10.0});
  const ValidityReport r = paper_check(*y);
  EXPECT_TRUE(r.in_class) << r.message;
  EXPECT_TRUE(r.proven);
  EXPECT_TRUE(std::isinf(r.checked_window.second));
  const double closed = 0.2 * std::numbers::pi / std::sqrt(15.0);
  EXPECT_NEAR(r.sup_ratio, closed, 1e-6);
  EXPECT_NEAR(r.inf_ratio, -closed, 1e-6);
  double lo = 0, hi = 0;
  for (int i = 0; i <= 1000000; ++i) {
    const double t = 10.0 * i / 1000000, th = 2 * std::numbers::pi * t / 10;
    const double v = 0.1 * std::numbers::pi * std::cos(th) / (2 + 0.5 * std::sin(th));
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_GE(r.sup_ratio, hi);
  EXPECT_LE(r.inf_ratio, lo);
  EXPECT_LE(r.sup_bracket.first, closed);
  EXPECT_GE(r.sup_bracket.second, closed);
  EXPECT_GT(r.boxes, 0);
  EXPECT_NE(r.method.find(std::to_string(r.boxes) + " boxes"), std::string::npos) << r.method;
}

TEST(ValidityProof, ACallableReferenceIsNeverProvenInClass) {
  const double period = 2 * std::numbers::pi;
  const FormulaReference y(
      AgeFunction::callable([](double t) { return 2 + 0.5 * std::sin(t); }, "sampled y"),
      AgeFunction::callable([](double t) { return 0.5 * std::cos(t); }, "sampled y'"),
      {ReferenceTail::Kind::kPeriodic, period});
  EXPECT_EQ(y.log_derivative_enclosure(), nullptr);
  const ValidityReport r = paper_check(y);
  EXPECT_FALSE(r.in_class);
  EXPECT_FALSE(r.proven);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_NE(r.reason.find("no interval enclosure"), std::string::npos) << r.reason;
  EXPECT_NE(r.method.find("not a proof"), std::string::npos) << r.method;
  EXPECT_NE(r.message.find("NOT PROVEN"), std::string::npos) << r.message;
  // A violation found by the samples is still a fact.
  const FormulaReference fast(
      AgeFunction::callable([](double t) { return 2 + 1.5 * std::sin(t); }, "fast y"),
      AgeFunction::callable([](double t) { return 1.5 * std::cos(t); }, "fast y'"),
      {ReferenceTail::Kind::kPeriodic, period});
  const ValidityReport v = paper_check(fast);
  EXPECT_FALSE(v.in_class);
  EXPECT_TRUE(v.proven);
  EXPECT_FALSE(v.violations.empty());
}

// y = exp(a sin t), v' = a cos t: sup a, 1e-8 below the limit 0.5. Twenty boxes cannot
// separate it from the limit; the default budget can.
TEST(ValidityProof, AnExhaustedBudgetIsNotProvenAndGivesTheBracket) {
  const double a = 0.5 - 1e-8;
  const ReferencePtr y =
      make_formula_reference("exp(" + format_number(a) + "*sin(t))", "", {},
                             {ReferenceTail::Kind::kPeriodic, 2 * std::numbers::pi});
  ValidityOptions o;
  o.bounds.max_boxes = 10;
  const ValidityReport r = paper_check(*y, o);
  EXPECT_FALSE(r.in_class);
  EXPECT_FALSE(r.proven) << r.message;
  EXPECT_TRUE(r.violations.empty());
  EXPECT_LE(r.sup_bracket.first, a);
  EXPECT_GE(r.sup_bracket.second, 0.5);  // not separated from the limit
  EXPECT_LE(r.boxes, 2 * (10 + 1));      // the sup and the inf, each one halving past 10
  EXPECT_NE(r.reason.find("did not decide the class within " + std::to_string(r.boxes) + " boxes"),
            std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("sup y_ref'/y_ref in ["), std::string::npos) << r.reason;
  EXPECT_TRUE(std::isfinite(r.checked_window.second));
  const ValidityReport proven = paper_check(*y);
  EXPECT_TRUE(proven.in_class) << proven.message;
  EXPECT_TRUE(proven.proven);
  EXPECT_NEAR(proven.sup_ratio, a, 1e-12);
  EXPECT_LT(proven.sup_ratio, 0.5);
}

// y = 1.5 + sin t - 0.9 sin t = 1.5 + 0.1 sin t > 0, but the enclosure of the sum on
// [0, 2 pi] reaches below 0 ([-0.4, 3.4]): one cell proves nothing, and the values
// reached (|v'| <= 0.07) must not count as a proof.
TEST(ValidityProof, ValuesBetweenUnresolvedCellsAreNotAProof) {
  const ReferencePtr y = make_formula_reference(
      "1.5 + sin(t) - 0.9*sin(t)", "", {}, {ReferenceTail::Kind::kPeriodic, 2 * std::numbers::pi});
  ValidityOptions o;
  o.bounds.max_boxes = 1;
  const ValidityReport r = paper_check(*y, o);
  EXPECT_FALSE(r.in_class);
  EXPECT_FALSE(r.proven) << r.message;
  EXPECT_TRUE(std::isinf(r.sup_bracket.second));
  EXPECT_LT(r.sup_ratio, 0.5);  // the value reached
  EXPECT_NE(r.reason.find("inf]"), std::string::npos) << r.reason;
  const ValidityReport proven = paper_check(*y);
  EXPECT_TRUE(proven.in_class) << proven.message;
  EXPECT_TRUE(proven.proven);
  // sup of 0.1 cos t / (1.5 + 0.1 sin t) = 0.1 / sqrt(1.5^2 - 0.1^2) at sin t = -0.1 / 1.5.
  EXPECT_NEAR(proven.sup_ratio, 0.1 / std::sqrt(2.25 - 0.01), 1e-9);
}

TEST(ValidityProof, WrongDerivativeIsAnInputErrorSayingWhereAndByHowMuch) {
  const InputError e = input_error([] {
    make_formula_reference("1 + 0.5*sin(t)", "0", {},
                           {ReferenceTail::Kind::kPeriodic, 2 * std::numbers::pi});
  });
  EXPECT_EQ(e.field(), "reference.derivative");
  // The reported rate is y' = 0.5 cos t at the reported t, and the difference is all of it.
  double t = -1, rate = 0, difference = 0;
  ASSERT_EQ(std::sscanf(e.rule().c_str(),
                        "must be the derivative of y: at t = %lf it gives 0 but y changes at the "
                        "rate %lf (difference %lf",
                        &t, &rate, &difference),
            3)
      << e.rule();
  EXPECT_NEAR(rate, 0.5 * std::cos(t), 1e-5);
  EXPECT_NEAR(difference, std::abs(rate), 1e-6);
  EXPECT_GT(difference, 0.1);
}

TEST(ValidityProof, OmittedDerivativeIsComputedAccurately) {
  const ReferencePtr y = make_formula_reference(
      "1 + 0.5*sin(t)", "", {}, {ReferenceTail::Kind::kPeriodic, 2 * std::numbers::pi});
  double worst = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 20.0 * i / 1000;
    worst = std::max(worst, std::abs(y->derivative(t) - 0.5 * std::cos(t)));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(ValidityProof, DeclaredTailsAreCheckedAgainstTheFormula) {
  const InputError constant = input_error([] {
    make_formula_reference("1 + 0.1*t", "0.1", {}, {ReferenceTail::Kind::kConstantAfter, 5.0});
  });
  EXPECT_EQ(constant.field(), "reference.tail_time");
  EXPECT_NE(constant.rule().find("constant_after"), std::string::npos) << constant.rule();
  const InputError periodic = input_error([] {
    make_formula_reference("1 + 0.1*sin(t)", "0.1*cos(t)", {},
                           {ReferenceTail::Kind::kPeriodic, 6.0});
  });
  EXPECT_EQ(periodic.field(), "reference.tail_time");
  EXPECT_NE(periodic.rule().find("periodic"), std::string::npos) << periodic.rule();
}

TEST(ValidityProof, AKinkWhereTheConstantTailBeginsIsNotC1) {
  // y = 1 + 0.1 min(t, 5): constant after 5 (the tail holds), but v' jumps from 0.1/1.5 to 0.
  const ReferencePtr y =
      make_formula_reference("1 + 0.1*min(t, 5)", "", {}, {ReferenceTail::Kind::kConstantAfter, 5});
  const ValidityReport r = paper_check(*y);
  EXPECT_FALSE(r.in_class);
  EXPECT_TRUE(r.proven);
  EXPECT_NE(r.reason.find("not C1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find(std::to_string(0.1 / 1.5).substr(0, 6)), std::string::npos) << r.reason;
}

TEST(ValidityProof, SplineWhoseSlopeJumpsAtTheHoldIsNotInClass) {
  // Coefficients on a line: v = 0.1 t on [0, 10], so v'(10-) = 0.1 and v' = 0 after.
  const BsplineBasis basis = BsplineBasis::clamped(3, 4, 10.0);
  Eigen::VectorXd p(basis.num_parameters());
  for (int i = 0; i < p.size(); ++i) p[i] = 0.1 * basis.knots().segment(i + 1, 3).mean();
  const BsplineLogReference ref(basis, p);
  EXPECT_NEAR(ref.log_derivative(9.999), 0.1, 1e-12);  // linear precision of the spline
  const ValidityReport r = paper_check(ref);
  EXPECT_FALSE(r.in_class);
  EXPECT_TRUE(r.proven);
  EXPECT_NE(r.reason.find("jumps to 0 where the hold begins"), std::string::npos) << r.reason;
  EXPECT_NE(r.message.find("NOT in class"), std::string::npos);
}

TEST(ValidityProof, DegreeOneSplineIsNotInClass) {
  const BsplineBasis basis = BsplineBasis::periodic(1, 4, 4.0);
  Eigen::VectorXd p(basis.num_parameters());
  for (int i = 0; i < p.size(); ++i) p[i] = 0.01 * (i % 2);
  const ValidityReport r = paper_check(BsplineLogReference(basis, p));
  EXPECT_FALSE(r.in_class);
  EXPECT_NE(r.reason.find("degree-1"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace yieldtrack
