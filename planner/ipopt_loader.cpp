// solve_with_ipopt for the planner library: forwards to the module
// libyieldtrack_ipopt.so, loaded at the first solve (model/module_loader.h), so
// that programs load Ipopt, MUMPS and LAPACK only when they plan.
#include "planner/ipopt_adapter.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/module_loader.h>

namespace yieldtrack {

IpoptOutcome solve_with_ipopt(const NlpProblem& problem, const IpoptSettings& settings) {
  using Entry = void (*)(const NlpProblem*, const IpoptSettings*, IpoptOutcome*);
  static const Entry entry =
      reinterpret_cast<Entry>(module_symbol("yieldtrack_ipopt", "yieldtrack_ipopt_solve"));
  IpoptOutcome outcome;
  entry(&problem, &settings, &outcome);
  if (!outcome.error.empty()) throw NumericalError(outcome.error);
  return outcome;
}

}  // namespace yieldtrack
