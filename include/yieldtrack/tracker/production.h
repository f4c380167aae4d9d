// What the plant produced in a run, beside what the plan promised:
//   harvest             int_0^T D y dt                 (always)
//   revenue             int_0^T w D y dt               (a price w(t): harvest plans)
//   demand_misfit       int_0^T (D y - d)^2 dt         (a demand d(t): demand plans)
//   capacity_violations the intervals [t0, t1] where y left [y_min, y_max]
// The integrals are extra states of the closed-loop ODE (same error control as
// the loop); the violation intervals are found on the output grid, their ends
// placed by linear interpolation of y between the bracketing samples.
// Thread-safety: value types; production_report is a pure function.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/reference.h>

namespace yieldtrack {

struct ProductionOptions {
  std::optional<AgeFunction> weight;  // w(t), the price of the harvest
  std::optional<AgeFunction> demand;  // d(t)
  std::optional<double> y_min, y_max;
};

struct ProductionReport {
  double harvest = 0;
  std::optional<double> revenue, demand_misfit;
  // Empty optional: no capacity bounds given (not applicable).
  std::optional<std::vector<std::pair<double, double>>> capacity_violations;
};

// Intervals of the series (t, y) outside [y_min, y_max] (either may be absent).
std::vector<std::pair<double, double>> capacity_violations(const std::vector<double>& t,
                                                           const std::vector<double>& y,
                                                           std::optional<double> y_min,
                                                           std::optional<double> y_max);

struct ClosedLoopResult;
// The report of a run: its integrals, and the violations when bounds are given.
ProductionReport production_report(const ClosedLoopResult& run, const ProductionOptions& options);

// The production the reference itself promises over [0, horizon]: D_ref y_ref
// with D_ref = planning_dilution - y_ref'/y_ref, by composite Simpson on
// `intervals` (even) equal steps; its capacity violations on that grid.
ProductionReport planned_production(const YieldReference& reference, double planning_dilution,
                                    const ProductionOptions& options, double horizon,
                                    int intervals = 4000);

}  // namespace yieldtrack
