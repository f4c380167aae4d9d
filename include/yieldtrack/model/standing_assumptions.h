// The standing assumptions a claim rests on, checked in one place: every
// command and library entry point (analyze_model, verify_tracking,
// certify_scenario, plan_reference, run_pipeline, the sweep's cases and the
// Python functions) calls check_standing_assumptions for what it claims.
//   A1  k, p >= 0 with positive integral, mu >= 0 on [0, A] (proven by interval arithmetic)
//   A2  0 <= D_min < D_max (the input bounds the controller saturates at)
//   B1  D* in (D_min, D_max)
//   A3  x0 > 0 on [0, A] and x0(0) = <k, x0> (BC)        when an initial profile is involved
//   B2  y_ref in Y: D* - D_max < y_ref'/y_ref < D* - D_min  when a reference is involved
//   B3  exists lambda > 0 with int |k~ - lambda int_a^A k~ / int s k~| da < 1 (and sigma_max)
// require_standing_assumptions turns the ones the input breaks into an
// InputError naming the field; a claim (a certificate VALID) needs every
// checked one proven: gaps() lists those that fail or are not proven.
//
// Thread safety: pure functions of their arguments; StandingAssumptions is a value.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/initial_profile.h>
#include <yieldtrack/model/reference.h>
#include <yieldtrack/model/validity.h>

namespace yieldtrack {

// What a claim is about. `equilibrium` is required (the model whose D* and
// k~ the claim uses: a scenario's simulated plant); the input bounds are the
// controller's (a scenario's planning model's dilution_bounds).
struct AssumptionSubject {
  const Equilibrium* equilibrium = nullptr;
  double dilution_min = 0, dilution_max = 0;
  const AgeFunction* initial_profile = nullptr;  // x0, resolved: A3 when given
  const YieldReference* reference = nullptr;     // y_ref: B2 when given
  double reference_dilution = 0;                 // the D* B2 is checked for (0: the equilibrium's)
  ValidityOptions validity;
  const ValidityReport* known_validity = nullptr;  // B2 already checked for the same D*, bounds
  bool b3 = true;                                  // B3 and sigma_max (claims on the closed loop)
  bool model = true;  // A1, A2 and B1; false: left unchecked (known from an earlier call)
};

struct StandingAssumptions {
  AssumptionCheck a1, a2, b1;
  std::optional<A3Check> a3;
  std::optional<ValidityReport> b2;
  std::optional<B3Check> b3;
  double dilution_min = 0, dilution_max = 0;  // the bounds A2 and B1 were checked for
  // One line for each checked assumption that fails or is not proven; empty
  // when every checked one is proven.
  std::vector<std::string> gaps() const;
};

StandingAssumptions check_standing_assumptions(const AssumptionSubject& subject);

// The input fields the assumptions are about (JSON paths or options).
struct AssumptionFields {
  std::string model = "model";                      // A1
  std::string bounds = "model.dilution_bounds";     // A2, B1
  std::string initial_profile = "initial_profile";  // A3
  std::string reference = "reference";              // B2
  std::string reference_value;                      // what names the reference (its type)
};

// Throws InputError(field, value, the check's message) for the first
// assumption the input breaks, in the order A2, A1, B1, A3 and, unless
// `allow_invalid_reference`, B2 when its failure is proven. B3 failing and
// the unproven ones do not throw: they make a claim NOT VALID (gaps()).
void require_standing_assumptions(const StandingAssumptions& checks,
                                  const AssumptionFields& fields = {},
                                  bool allow_invalid_reference = false);

}  // namespace yieldtrack
