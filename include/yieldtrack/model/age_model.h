// The McKendrick-von Foerster chemostat (PDE), (BC), (OE):
//   x_t + x_a = -(mu(a) + D(t)) x,   x(0,t) = <k, x[t]>,   y = <p, x[t]>,
// on ages [0, A], with the input D(t) in [D_min, D_max] (A2).
//
// ModelSpec is what the user wrote (formulas with constants, an optional
// calibration); AgeModel is the resolved model the numerics use.
//
// Thread safety: the specs and AgeModel are values whose functions are immutable
// (model/age_function.h); safe to share read-only. build_model keeps no state and is safe to call
// from any thread.
#pragma once

#include <optional>
#include <string>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/effective_support.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/units.h>

namespace yieldtrack {

// A function as written by the user: a formula text, or a table.
struct FunctionSpec {
  std::string formula;          // used when table_a is empty
  std::vector<double> table_a;  // table abscissae (ages)
  std::vector<double> table_value;
  std::string field;  // JSON path for error messages, e.g. "model.mortality"
};

// Solve for one constant so that D* equals a target (the paper's k0).
struct Calibration {
  std::string constant;             // name in ModelSpec::constants
  double equilibrium_dilution = 0;  // target D*
};

struct ModelSpec {
  double age_max = 0;          // A
  FunctionSpec mortality;      // mu(a)
  FunctionSpec birth_kernel;   // k(a)
  FunctionSpec output_weight;  // p(a)
  Constants constants;
  double dilution_min = 0;  // D_min
  double dilution_max = 0;  // D_max
  std::optional<Calibration> calibrate;
  ModelUnits units;  // labels only (model/units.h)
  std::string path;  // JSON path of the model, prefixes non-function fields
};

struct AgeModel {
  double age_max = 0;                      // A: the end of the ages computed on
  AgeFunction mortality;                   // mu(a)
  AgeFunction birth_kernel;                // k(a)
  AgeFunction output_weight;               // p(a)
  double dilution_min = 0;                 // D_min
  double dilution_max = 0;                 // D_max
  Constants constants;                     // after calibration
  std::optional<Calibration> calibration;  // what was calibrated, if anything
  ModelUnits units;                        // labels only (model/units.h)
  // Set by build_model: when the survival underflows before the written A,
  // age_max is the end of the effective support (model/effective_support.h).
  EffectiveSupport support;
  // The A the user wrote (age_max unless build_model truncated the axis).
  double written_age_max() const { return support.truncated ? support.written_age_max : age_max; }
};

// Builds the functions (InputError on bad formulas/tables) and performs the
// calibration if asked (InputError if the target D* cannot be reached).
// When exp(-int mu) max(|k|, |p|) falls below 1e-300 of its maximum for good
// at some c < A (effective_support), the model is built, calibrated and
// computed on [0, c]: age_max = c, support says so and why.
// Checks only what is needed to build (A > 0, finite numbers, mu, k and p
// finite on [0, A] by require_finite_on_ages, and continuous: a formula
// proven to jump in (0, A) is InputError(field, formula, "jumps at a = 1.43;
// A1 needs k continuous ...")); the signs of A1, A2, B1, B3 are reported by
// check_assumptions().
AgeModel build_model(const ModelSpec& spec);

// Nothing when f is proven finite on [0, A] by its enclosures (at most 16
// cells, model/function_bounds.h); otherwise InputError(field, "<value> at
// a = <age>", ...) at the first age where f is not finite, among a = 0, A,
// the table nodes and 1025 equally spaced ages (a sampled check: a callable
// or a formula singular only between the samples passes it).
void require_finite_on_ages(const AgeFunction& f, double age_max, const std::string& field);
// The error require_finite_on_ages() throws for `value` at age a.
InputError not_finite_on_ages(const std::string& field, double value, double a, double age_max);

// When a quadrature on [0, A] finds int f = 0: an age a = A 2^{-j}
// (j = 1..60) where f(a) > 0, so that the error can say the quadrature does
// not see where f lives (a tiny part of a huge age axis), or nothing.
std::optional<double> unresolved_positive_age(const AgeFunction& f, double age_max);

// The breakpoints of mu, k and p in (0, A) (table nodes, the kinks of
// formulas: AgeFunction::breakpoints(0, A)), ascending: the panel boundaries
// of every age quadrature.
std::vector<double> breakpoints(const AgeModel& model);

// A formula or table function from its spec (variable "a" for ages, "t" for times).
AgeFunction make_function(const FunctionSpec& spec, const Constants& constants,
                          const std::string& variable = "a");
// InputError at `spec.field`.a[i] when a table age lies outside [0, A].
void check_table_ages(const FunctionSpec& spec, double age_max);

}  // namespace yieldtrack
