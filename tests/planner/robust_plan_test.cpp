// A min-time start-up planned for every plant of a box, checked against D*
// of the box's extreme plants in closed form: mu = m, k = b0 e^{-r a} on
// [0, A] give 1 = b0 (1 - e^{-(D+m+r) A}) / (D + m + r), solved by bisection.
// The robust plan keeps D*(theta) - v'(t) in [D_min + margin, D_max - margin]
// for those plants at 20001 sampled times; the nominal plan does not.
#include <gtest/gtest.h>

#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/planner/robust_plan.h>

namespace yieldtrack {
namespace {

constexpr double kAge = 3, kRate = 0.7;

double closed_form_dilution(double b0, double m) {
  auto residual = [&](double d) {
    const double s = d + m + kRate;
    return b0 * (1 - std::exp(-s * kAge)) / s - 1;
  };
  double lo = -0.5, hi = 5;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

AgeModel exponential_model() {
  ModelSpec spec;
  spec.age_max = kAge;
  spec.mortality = {"m", {}, {}, "mortality"};
  spec.birth_kernel = {"b0*exp(-0.7*a)", {}, {}, "birth_kernel"};
  spec.output_weight = {"1", {}, {}, "output_weight"};
  spec.constants = {{"m", 0.2}, {"b0", 3.0}};
  spec.dilution_min = 0.3, spec.dilution_max = 2.5;
  return build_model(spec);
}

Uncertainty test_box() {
  Uncertainty u;
  u.constants = {{"b0", {2.8, 3.2}}, {"m", {0.15, 0.25}}};
  return u;
}

// min and max over t of D*(plant) - v'(t) sampled on the plan's domain and
// after it (v' = 0 after a transition).
std::pair<double, double> regime_dilution(const PlannedReference& planned, double dstar) {
  const BsplineLogReference& ref = *planned.reference;
  const double T = ref.basis().domain_end();
  double lo = dstar, hi = dstar;
  for (int i = 0; i <= 20000; ++i) {
    const double d = dstar - ref.log_derivative(T * i / 20000);
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  return {lo, hi};
}

PlanRequest startup_request() {
  PlanRequest r;
  r.from = 1, r.to = 3, r.knots = 16, r.degree = 5, r.margin = 0.05;
  r.objective = PlanObjectiveType::kMinTime;
  return r;
}

TEST(RobustPlan, MinTimePlanStaysInClassYForTheExtremePlants) {
  const AgeModel model = exponential_model();
  const PlannedReference robust = plan_robust_reference(startup_request(), model, test_box());
  ASSERT_TRUE(robust.summary.ok) << robust.summary.full_report();
  ASSERT_TRUE(robust.enclosure);
  const PlannedReference nominal = plan_reference(startup_request(), model);
  ASSERT_TRUE(nominal.summary.ok);
  bool nominal_leaves = false;
  double dstar_lo = 1e300;
  for (double b0 : {2.8, 3.2})
    for (double m : {0.15, 0.25}) {
      const double dstar = closed_form_dilution(b0, m);
      dstar_lo = std::min(dstar_lo, dstar);
      EXPECT_TRUE(robust.enclosure->lo <= dstar && dstar <= robust.enclosure->hi);
      const auto [lo, hi] = regime_dilution(robust, dstar);
      EXPECT_GE(lo, model.dilution_min + 0.05 - 1e-7) << "b0 = " << b0 << ", m = " << m;
      EXPECT_LE(hi, model.dilution_max - 0.05 + 1e-7) << "b0 = " << b0 << ", m = " << m;
      const auto [nominal_lo, nominal_hi] = regime_dilution(nominal, dstar);
      nominal_leaves |= nominal_lo < model.dilution_min || nominal_hi > model.dilution_max;
    }
  EXPECT_TRUE(nominal_leaves);
  // A start-up is limited by the least D*: T ~ ln 3 / (D*_lo - D_min - margin).
  EXPECT_GT(robust.summary.objective, std::log(3.0) / (dstar_lo - 0.3 - 0.05) - 1e-9);
  EXPECT_GT(robust.summary.objective, nominal.summary.objective);
  EXPECT_NE(robust_plan_line(robust).find("robust class Y proven for the box b0 \u2208 [2.8, 3.2]"),
            std::string::npos);
}

TEST(RobustPlan, RefusesAnEquilibriumIntervalBesideTheBox) {
  PlanRequest r = startup_request();
  r.equilibrium_interval = std::make_pair(0.9, 1.1);
  try {
    plan_robust_reference(r, exponential_model(), test_box());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "equilibrium_interval");
  }
}

}  // namespace
}  // namespace yieldtrack
