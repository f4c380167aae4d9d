// The paper's standing assumptions, checked, never assumed:
//   A1  k, p >= 0 with positive integral; mu >= 0 (the signs proven by
//       interval arithmetic, model/function_bounds.h; `proven` is false when a
//       callable could only be sampled)
//   A2  D_min < D_max (and D_min >= 0)
//   B1  D* in (D_min, D_max)
//   B3  exists lambda > 0: int_0^A |k~(a) - lambda int_a^A k~ / int s k~| da < 1
// and, for the certificate, the largest sigma for which the weighted form
//   int_0^A e^{sigma a} |k~(a) - lambda int_a^A k~ / int s k~| da < 1
// holds for some lambda (proof of Theorem 1).
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <string>

#include <yieldtrack/model/age_model.h>
#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {

struct AssumptionCheck {
  bool ok = false;      // nothing contradicts the assumption
  bool proven = true;   // ... and it is proven (A1: false when a sign rests on samples only)
  std::string message;  // what was found, with numbers; the fix where one exists
};

struct B3Check {
  bool ok = false;
  std::string message;
  double lambda = 0;     // minimiser of the unweighted integral
  double value = 0;      // the unweighted integral at lambda (< 1 for B3)
  double sigma_max = 0;  // sup of sigma with weighted integral < 1 for some lambda
  double lambda_at_sigma_max = 0;
};

// The B3 integral  int e^{sigma a} |k~ - lambda tail/mean| da  for given sigma, lambda.
double b3_integral(const Equilibrium& equilibrium, double lambda, double sigma = 0.0);

// The lambda in [0, 2] that minimises the weighted B3 integral at sigma (the
// root of its slope in lambda, the integral being convex), and the integral there.
struct B3Minimum {
  double lambda = 0, value = 0;
};
B3Minimum minimise_b3(const Equilibrium& equilibrium, double sigma);

AssumptionCheck check_a1(const AgeModel& model);
AssumptionCheck check_a2(const AgeModel& model);
AssumptionCheck check_a2(double dilution_min, double dilution_max);
AssumptionCheck check_b1(const AgeModel& model, double equilibrium_dilution);
AssumptionCheck check_b1(double dilution_min, double dilution_max, double equilibrium_dilution);
B3Check check_b3(const Equilibrium& equilibrium);

}  // namespace yieldtrack
