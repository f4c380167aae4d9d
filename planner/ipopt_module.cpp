// Entry point of the module libyieldtrack_ipopt.so (planner/ipopt_adapter.cpp
// linked with Ipopt); planner/ipopt_loader.cpp opens it at the first solve.
#include "planner/ipopt_adapter.h"

extern "C" __attribute__((visibility("default"))) void yieldtrack_ipopt_solve(
    const yieldtrack::NlpProblem* problem, const yieldtrack::IpoptSettings* settings,
    yieldtrack::IpoptOutcome* outcome) {
  *outcome = yieldtrack::solve_with_ipopt(*problem, *settings);
}
