// Planning on the paper's trial system (D* = 1, D in [0.5, 1.5]), checked
// against closed forms, the paper's polynomial transition, dense sampling of
// v' (independent of the convex-hull argument) and Ipopt's derivative checker.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/planner/planner.h>

namespace yieldtrack {
namespace {

constexpr double kDStar = 1.0, kDMin = 0.5, kDMax = 1.5;

// inf and sup of v' sampled on [0, span] (plus the tail value 0 for transitions).
std::pair<double, double> sampled_range(const YieldReference& ref, double span, bool hold) {
  double lo = hold ? 0.0 : INFINITY, hi = hold ? 0.0 : -INFINITY;
  for (int i = 0; i <= 100000; ++i) {
    const double d = ref.log_derivative(span * i / 100000);
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  return {lo, hi};
}

// Dense re-check of a planned reference against the box it was planned for.
void expect_valid(const PlannedReference& planned, double margin, double d_lo = kDStar,
                  double d_hi = kDStar) {
  ASSERT_TRUE(planned.summary.ok) << planned.summary.full_report();
  const auto& ref = *planned.reference;
  const bool hold = ref.tail().kind == ReferenceTail::Kind::kConstantAfter;
  const auto [lo, hi] = sampled_range(ref, ref.tail().time, hold);
  EXPECT_LE(hi, d_lo - kDMin - margin + 1e-7);
  EXPECT_GE(lo, d_hi - kDMax + margin - 1e-7);
  EXPECT_NEAR(hi, planned.summary.sup_ratio, 1e-6);
  EXPECT_NEAR(lo, planned.summary.inf_ratio, 1e-6);
}

PlanRequest startup(PlanObjectiveType type, double horizon, int knots) {
  PlanRequest r;
  r.kind = PlanKind::kTransition;
  r.from = 1.0, r.to = 3.0;
  r.objective = type;
  r.horizon = horizon;
  r.knots = knots;
  r.margin = 0.05;
  return r;
}

// The paper's transition (yref_tran) y = 1 + 2 (10 s^3 - 15 s^4 + 6 s^5), s = t/tD:
// sup y'/y = tD^-1 max_s 60 s^2 (1-s)^2 / y(s), computed by dense sampling.
double polynomial_sup_times_duration() {
  double best = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double s = i / 200000.0;
    const double y = 1 + 2 * s * s * s * (10 - 15 * s + 6 * s * s);
    best = std::max(best, 60 * s * s * (1 - s) * (1 - s) / y);
  }
  return best;
}

TEST(Planner, PolynomialReferenceFigures) {
  const double c = polynomial_sup_times_duration();
  EXPECT_NEAR(c / 0.45, 4.72, 0.005);         // duration needed for margin 0.05
  EXPECT_NEAR(0.5 - c / 5.0, 0.075, 0.0005);  // margin at duration 5
}

TEST(Planner, MinTimeBeatsPolynomialAndApproachesTheSlopeBound) {
  const double polynomial_duration = polynomial_sup_times_duration() / 0.45;
  const double bound = std::log(3.0) / 0.45;
  double previous = INFINITY;
  for (int knots : {4, 8, 16, 32}) {
    const PlannedReference planned =
        plan_reference(startup(PlanObjectiveType::kMinTime, 0.0, knots), kDStar, kDMin, kDMax);
    expect_valid(planned, 0.05);
    const double T = planned.summary.objective;
    std::printf("min_time, %2d knot intervals: T = %.6f (bound %.6f, gap %.4f)\n", knots, T, bound,
                T - bound);
    // With 4 intervals only one coefficient is free (T = 2 ln3/0.45 exactly).
    if (knots >= 8) {
      EXPECT_LT(T, polynomial_duration);
    }
    EXPECT_GE(T, bound - 1e-9);
    EXPECT_LT(T, previous + 1e-9);
    EXPECT_NEAR(planned.reference->tail().time, T, 1e-12);
    EXPECT_NEAR(planned.reference->value(T), 3.0, 1e-9);
    EXPECT_NEAR(planned.reference->value(0.0), 1.0, 1e-9);
    previous = T;
  }
  EXPECT_LT(previous - bound, 0.1 * (polynomial_duration - bound));
  for (int knots : {4, 8, 16, 32}) {  // degree 5, for the table in README.md
    PlanRequest r = startup(PlanObjectiveType::kMinTime, 0.0, knots);
    r.degree = 5;
    const PlannedReference planned = plan_reference(r, kDStar, kDMin, kDMax);
    expect_valid(planned, 0.05);
    std::printf("min_time degree 5, %2d knot intervals: T = %.6f\n", knots,
                planned.summary.objective);
    EXPECT_GE(planned.summary.objective, bound - 1e-9);
  }
}

TEST(Planner, MarginAtDurationFiveIsThreeTimesThePolynomials) {
  const PlannedReference planned =
      plan_reference(startup(PlanObjectiveType::kMargin, 5.0, 16), kDStar, kDMin, kDMax);
  expect_valid(planned, 0.0);
  EXPECT_GE(planned.summary.margin, 3 * 0.075);
  EXPECT_LE(planned.summary.margin, 0.5 - std::log(3.0) / 5.0 + 1e-9);  // mean slope bound
  EXPECT_NEAR(planned.summary.objective, planned.summary.margin, 1e-6);
}

TEST(Planner, TooShortTransitionNamesTheShortestFeasibleDuration) {
  const PlannedReference planned =
      plan_reference(startup(PlanObjectiveType::kHarvest, 2.0, 8), kDStar, kDMin, kDMax);
  EXPECT_FALSE(planned.summary.ok);
  EXPECT_EQ(planned.reference, nullptr);
  ASSERT_TRUE(planned.summary.shortest_duration);
  EXPECT_GT(*planned.summary.shortest_duration, std::log(3.0) / 0.45);
  EXPECT_NE(planned.summary.message.find("needs duration >= "), std::string::npos);
  EXPECT_THROW(planned.summary.require_usable(), InputError);
}

PlanRequest periodic_harvest(int knots) {
  PlanRequest r;
  r.kind = PlanKind::kPeriodic;
  r.objective = PlanObjectiveType::kHarvest;
  r.horizon = 2.0;
  r.knots = knots;
  r.y_min = 1.0, r.y_max = 3.0;
  r.margin = 0.02;
  r.weight = AgeFunction::formula("1+0.8*sin(2*pi*t/2)", {}, "objective.weight", "t");
  return r;
}

TEST(Planner, PeriodicHarvestUnderFastPriceBeatsSteadyState) {
  const PlannedReference planned = plan_reference(periodic_harvest(20), kDStar, kDMin, kDMax);
  expect_valid(planned, 0.02);
  ASSERT_TRUE(planned.summary.objective_steady_state);
  // Best constant: y = y_max, harvest D* y_max mean(w) = 3.
  EXPECT_NEAR(*planned.summary.objective_steady_state, 3.0, 1e-9);
  EXPECT_GT(planned.summary.objective, *planned.summary.objective_steady_state + 1e-3);
  // Independent re-evaluation of the objective by a fine midpoint rule.
  const auto& ref = *planned.reference;
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * (i + 0.5) / n;
    sum += (1 + 0.8 * std::sin(M_PI * t)) * (kDStar - ref.log_derivative(t)) * ref.value(t);
  }
  EXPECT_NEAR(sum / n, planned.summary.objective, 1e-6);
  for (double t = 0; t < 2; t += 0.01) {
    EXPECT_GE(ref.value(t), 1.0 - 1e-9);
    EXPECT_LE(ref.value(t), 3.0 + 1e-9);
  }
}

TEST(Planner, SlowPriceGivesNoGainOverSteadyState) {
  // With w = 1, (1/T) int (D* - v') e^v = D* mean(e^v) <= D* y_max for periodic v.
  PlanRequest r = periodic_harvest(12);
  r.weight = AgeFunction::constant(1.0);
  const PlannedReference planned = plan_reference(r, kDStar, kDMin, kDMax);
  ASSERT_TRUE(planned.summary.ok);
  EXPECT_NEAR(planned.summary.objective, 3.0, 1e-5);
  EXPECT_LE(planned.summary.objective, 3.0 + 1e-8);
}

TEST(Planner, DemandTracksAnAchievableProfile) {
  PlanRequest r;
  r.kind = PlanKind::kPeriodic;
  r.objective = PlanObjectiveType::kDemand;
  r.horizon = 12.0;
  r.knots = 24;
  r.y_min = 0.5, r.y_max = 4.0;
  r.smoothness = 1e-4;
  r.demand = AgeFunction::formula("2+0.5*sin(2*pi*t/12)", {}, "objective.demand", "t");
  const PlannedReference planned = plan_reference(r, kDStar, kDMin, kDMax);
  expect_valid(planned, PlanRequest::kDefaultMargin);
  ASSERT_TRUE(planned.summary.objective_steady_state);
  // Best constant y = mean(d)/D* = 2 leaves int (0.5 sin)^2 = 0.125 * 12 = 1.5.
  EXPECT_NEAR(*planned.summary.objective_steady_state, 1.5, 1e-9);
  EXPECT_LT(planned.summary.objective, 0.01 * *planned.summary.objective_steady_state);
}

TEST(Planner, RobustPlanStaysValidForEveryDStarInItsInterval) {
  PlanRequest r = startup(PlanObjectiveType::kMinTime, 0.0, 12);
  r.equilibrium_interval = std::make_pair(0.9, 1.15);
  const PlannedReference planned = plan_reference(r, kDStar, kDMin, kDMax);
  expect_valid(planned, 0.05, 0.9, 1.15);
  for (double d_star : {0.9, 0.95, 1.0, 1.05, 1.1, 1.15}) {
    const auto [lo, hi] = sampled_range(*planned.reference, planned.reference->tail().time, true);
    EXPECT_LT(hi, d_star - kDMin) << d_star;
    EXPECT_GT(lo, d_star - kDMax) << d_star;
  }
  // Narrower slope box than the nominal plan, so it takes longer.
  const PlannedReference nominal =
      plan_reference(startup(PlanObjectiveType::kMinTime, 0.0, 12), kDStar, kDMin, kDMax);
  EXPECT_GT(planned.summary.objective, nominal.summary.objective);
  EXPECT_NEAR(planned.summary.objective * 0.35, nominal.summary.objective * 0.45, 0.05);
}

TEST(Planner, SlewLimitIsRespectedEverywhere) {
  PlanRequest r = startup(PlanObjectiveType::kMinTime, 0.0, 16);
  r.slew = 0.3;
  const PlannedReference planned = plan_reference(r, kDStar, kDMin, kDMax);
  expect_valid(planned, 0.05);
  const auto& ref = *planned.reference;
  const double T = ref.tail().time;
  for (int i = 0; i <= 20000; ++i)
    EXPECT_LE(std::abs(ref.log_second_derivative(T * i / 20000)), 0.3 + 1e-7);
  const PlannedReference free_slew =
      plan_reference(startup(PlanObjectiveType::kMinTime, 0.0, 16), kDStar, kDMin, kDMax);
  EXPECT_GT(T, free_slew.summary.objective + 0.1);
}

TEST(Planner, SteadyStateClosedFormsMatchBruteForce) {
  PlanRequest r = periodic_harvest(10);
  r.weight = AgeFunction::formula("0.3-cos(pi*t)+0.2*t", {}, "w", "t");
  for (auto type : {PlanObjectiveType::kYield, PlanObjectiveType::kHarvest}) {
    r.objective = type;
    const double closed = *steady_state_objective(r, kDStar, kDMin, kDMax);
    double best = -INFINITY;
    for (double y = 1.0; y <= 3.0 + 1e-12; y += 0.01) {
      double sum = 0;
      for (int i = 0; i < 20000; ++i) {
        const double t = 2.0 * (i + 0.5) / 20000;
        sum += (0.3 - std::cos(M_PI * t) + 0.2 * t) * y *
               (type == PlanObjectiveType::kHarvest ? kDStar : 1.0);
      }
      best = std::max(best, sum / 20000);
    }
    EXPECT_NEAR(closed, best, 1e-6);
  }
}

// Ipopt's own derivative checker on every objective (with slew and smoothness).
std::string derivative_check_log(PlanRequest r) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("yieldtrack_derivative_check_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       objective_name(r.objective) + ".txt");
  PlanOptions options;
  options.derivative_test = "second-order";
  options.output_file = file.string();
  options.max_iterations = 3;
  plan_reference(r, kDStar, kDMin, kDMax, options);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(file);
  return text.str();
}

TEST(Planner, IpoptDerivativeCheckerFindsNoErrors) {
  std::vector<PlanRequest> requests;
  for (auto type :
       {PlanObjectiveType::kYield, PlanObjectiveType::kHarvest, PlanObjectiveType::kDemand}) {
    PlanRequest r = periodic_harvest(8);
    r.objective = type;
    r.smoothness = 0.01;
    r.slew = 2.0;
    r.demand = AgeFunction::formula("2+sin(pi*t)", {}, "d", "t");
    requests.push_back(r);
  }
  PlanRequest margin = startup(PlanObjectiveType::kMargin, 6.0, 6);
  margin.smoothness = 0.01, margin.slew = 1.0, margin.margin = 0.0;
  requests.push_back(margin);
  PlanRequest min_time = startup(PlanObjectiveType::kMinTime, 4.0, 6);
  min_time.smoothness = 0.01, min_time.slew = 1.0, min_time.degree = 5;
  requests.push_back(min_time);
  for (const PlanRequest& r : requests) {
    const std::string log = derivative_check_log(r);
    EXPECT_NE(log.find("Starting derivative checker"), std::string::npos)
        << objective_name(r.objective);
    EXPECT_NE(log.find("No errors detected by derivative checker"), std::string::npos)
        << objective_name(r.objective) << "\n"
        << log.substr(0, 3000);
  }
}

TEST(Planner, BadRequestsNameTheField) {
  auto field_of = [](PlanRequest r) {
    try {
      plan_reference(r, kDStar, kDMin, kDMax);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  PlanRequest r = startup(PlanObjectiveType::kMargin, 5.0, 8);
  PlanRequest bad = r;
  bad.knots = 2;  // degree 3 needs >= 3 intervals for the end conditions
  EXPECT_EQ(field_of(bad), "knots");
  bad = r, bad.degree = 4;
  EXPECT_EQ(field_of(bad), "degree");
  bad = r, bad.y_min = 2.0;
  EXPECT_EQ(field_of(bad), "from");
  bad = r, bad.y_min = 3.5, bad.y_max = 3.0;
  EXPECT_EQ(field_of(bad), "bounds");
  bad = r, bad.equilibrium_interval = std::make_pair(1.2, 0.8);
  EXPECT_EQ(field_of(bad), "equilibrium_interval");
  bad = r, bad.equilibrium_interval = std::make_pair(0.4, 1.2);  // D*_lo - D_min < margin
  EXPECT_EQ(field_of(bad), "equilibrium_interval");
  bad = r, bad.margin = 0.6;
  EXPECT_EQ(field_of(bad), "margin");
  bad = r, bad.horizon = 0.0;
  EXPECT_EQ(field_of(bad), "horizon");
  bad = periodic_harvest(8), bad.objective = PlanObjectiveType::kMinTime;
  EXPECT_EQ(field_of(bad), "objective.type");
  bad = periodic_harvest(8), bad.y_max.reset();
  EXPECT_EQ(field_of(bad), "bounds");
  bad = periodic_harvest(8),
  bad.weight = AgeFunction::formula("sqrt(t-1)", {}, "objective.weight", "t");
  EXPECT_EQ(field_of(bad), "objective.weight");
}

}  // namespace
}  // namespace yieldtrack
