// Entry point of the module libyieldtrack_ipopt.so (planner/ipopt_adapter.cpp
// linked with Ipopt); planner/ipopt_loader.cpp opens it at the first solve.
// The module may carry its own hidden copy of the C++ runtime (CMakeLists.txt:
// Ipopt linked from its archives), so no exception leaves it: a failure comes
// back as outcome->error and the loader throws it as a NumericalError.
#include <exception>

#include "planner/ipopt_adapter.h"

extern "C" __attribute__((visibility("default"))) void yieldtrack_ipopt_solve(
    const yieldtrack::NlpProblem* problem, const yieldtrack::IpoptSettings* settings,
    yieldtrack::IpoptOutcome* outcome) {
  try {
    *outcome = yieldtrack::solve_with_ipopt(*problem, *settings);
  } catch (const std::exception& failure) {
    outcome->error = failure.what();
  } catch (...) {
    outcome->error = "Ipopt module: unknown exception";
  }
}
