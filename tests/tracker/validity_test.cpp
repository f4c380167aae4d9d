// Validity class Y (ValidYref) on the paper's references, against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/references.h>
#include <yieldtrack/model/validity.h>

namespace yieldtrack {
namespace {

// D* = 1, D in [0.5, 1.5]: limits (-0.5, 0.5).
ValidityReport paper_check(const YieldReference& r) { return check_validity(r, 1.0, 0.5, 1.5); }

TEST(Validity, RampSupAndCriticalTime) {
  // sup y1/(y4 + y1 t) = y1/y4 = 2.5; valid once 0.75/(0.3 + 0.75 t) < 0.5: t > 1.6.
  ValidityReport r = paper_check(RampReference(0.3, 0.75));
  EXPECT_FALSE(r.in_class);
  EXPECT_DOUBLE_EQ(r.sup_ratio, 2.5);
  EXPECT_NEAR(r.t_crit, 1.6, 1e-10);
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].first, 0.0);
  EXPECT_NEAR(r.margin_lower, 0.5 - 2.5, 1e-14);
  EXPECT_TRUE(r.exhaustive);
}

TEST(Validity, PrintedPeriodicIsOutOfClass) {
  PaperPeriodicReference ref(0.79, 0.625, std::numbers::pi / 3);
  ValidityReport r = paper_check(ref);
  EXPECT_FALSE(r.in_class);
  EXPECT_NEAR(r.sup_ratio, 2.57, 0.005);
  EXPECT_NEAR(r.inf_ratio, -1.83, 0.005);
  EXPECT_TRUE(std::isinf(r.t_crit));  // periodic: the violation repeats forever
  // The refined sup is a true local maximum: no sample on a fine grid exceeds it.
  double best = -1e9;
  for (int i = 0; i <= 600000; ++i) best = std::max(best, ref.log_derivative(6.0 * i / 600000));
  EXPECT_GE(r.sup_ratio, best - 1e-12);
  EXPECT_LE(r.sup_ratio, best + 1e-6);
}

TEST(Validity, SmallPeriodicIsInClass) {
  ValidityReport r = paper_check(PaperPeriodicReference(1.0, 0.05, std::numbers::pi / 3));
  EXPECT_TRUE(r.in_class) << r.message;
  EXPECT_GT(r.margin_lower, 0);
  EXPECT_GT(r.margin_upper, 0);
  EXPECT_EQ(r.t_crit, 0.0);
}

// sup of v' for the transition from 1 to 3 over duration T, by a fine scan.
double transition_sup(double duration) {
  PolynomialTransitionReference ref(1, 3, duration);
  double best = 0;
  for (int i = 0; i <= 200000; ++i) best = std::max(best, ref.log_derivative(duration * i / 2e5));
  return best;
}

TEST(Validity, TransitionThresholdDuration) {
  ValidityReport at5 = paper_check(PolynomialTransitionReference(1, 3, 5));
  EXPECT_TRUE(at5.in_class);
  EXPECT_NEAR(at5.sup_ratio, 0.425, 5e-4);
  EXPECT_NEAR(at5.sup_ratio, transition_sup(5), 1e-9);
  EXPECT_NEAR(at5.margin_lower, 0.075, 5e-4);
  EXPECT_EQ(at5.inf_ratio, 0.0);  // monotone increase, constant tail
  // In class only for durations above ~4.25: sup scales as 1/T.
  EXPECT_FALSE(paper_check(PolynomialTransitionReference(1, 3, 4.24)).in_class);
  EXPECT_TRUE(paper_check(PolynomialTransitionReference(1, 3, 4.26)).in_class);
  ValidityReport at4 = paper_check(PolynomialTransitionReference(1, 3, 4));
  ASSERT_EQ(at4.violations.size(), 1u);
  // At the boundaries of the violation interval v' equals the limit 0.5.
  PolynomialTransitionReference ref4(1, 3, 4);
  EXPECT_NEAR(ref4.log_derivative(at4.violations[0].first), 0.5, 1e-9);
  EXPECT_NEAR(ref4.log_derivative(at4.violations[0].second), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(at4.t_crit, at4.violations[0].second);
}

TEST(Validity, ConstantTailOutsideClassNeverRecovers) {
  // D* = 0.4 outside [0.5, 1.5]: a constant reference violates the class forever.
  ValidityReport r = check_validity(ConstantReference(2.0), 0.4, 0.5, 1.5);
  EXPECT_FALSE(r.in_class);
  EXPECT_TRUE(std::isinf(r.t_crit));
}

TEST(Validity, NonPositiveReferenceIsInputError) {
  FormulaReference bad(AgeFunction::callable([](double t) { return 1.0 - t; }, "1-t"),
                       AgeFunction::constant(-1.0), {ReferenceTail::Kind::kUnbounded, 10});
  EXPECT_THROW(paper_check(bad), InputError);
  EXPECT_THROW(RampReference(-0.3, 1), InputError);
  EXPECT_THROW(PaperPeriodicReference(0.5, 0.6, 1), InputError);
  EXPECT_THROW(ConstantReference(0.0), InputError);
}

TEST(Validity, FormulaMatchesBuiltIn) {
  ReferencePtr f =
      make_formula_reference("0.3 + 0.75*t", "0.75", {}, {ReferenceTail::Kind::kUnbounded, 50});
  ValidityReport r = paper_check(*f);
  EXPECT_NEAR(r.sup_ratio, 2.5, 1e-12);
  EXPECT_NEAR(r.t_crit, 1.6, 1e-10);
  EXPECT_FALSE(r.exhaustive);
}

}  // namespace
}  // namespace yieldtrack
