// The thin bridge from an NlpProblem (planner/nlp_problem.h) to Ipopt's TNLP:
// it copies bounds, values and derivatives, sets the options and reports the
// solver's status. All the mathematics lives in the NlpProblem. Ipopt is
// Debian's shared library (pkg-config ipopt) with its linear solver, the
// sequential MUMPS.
//
// Thread safety: solve_with_ipopt may be called from any thread; every solve
// holds one library-wide lock (the sequential MUMPS keeps global Fortran
// state), so concurrent solves run one after the other.
#pragma once

#include <string>

#include <yieldtrack/planner/nlp_problem.h>

namespace yieldtrack {

struct IpoptSettings {
  double tolerance = 1e-9;               // Ipopt "tol"
  double constraint_tolerance = 1e-10;   // "constr_viol_tol"
  int max_iterations = 500;              // "max_iter"
  int print_level = 0;                   // 0: silent
  std::string derivative_test = "none";  // "none", "first-order", "second-order"
  std::string output_file;               // Ipopt "output_file" (empty: none)
  int file_print_level = 5;
  // Fewer linear solves, same solutions (docs/planner.md, "Solver options"):
  // on a plan's small KKT systems each MUMPS call costs more than the
  // factorisation itself.
  int min_refinement_steps = 0;  // "min_refinement_steps" (Ipopt: 1); refines when needed
  double constraint_multiplier_init_max = 0;  // "constr_mult_init_max" (Ipopt: 1000; 0: y0 = 0)
  int mumps_pivot_order = 4;                  // "mumps_pivot_order" (Ipopt: 7 automatic; 4 PORD)
  double barrier_init = 0.1;                  // "mu_init" (Ipopt's default)
  // Fewer pages touched, same numbers: MUMPS's workspace is its own estimate plus
  // this percentage (Ipopt: 1000); a factorisation that runs short is redone
  // with twice the percentage (Ipopt's own retry).
  int mumps_mem_percent = 100;  // "mumps_mem_percent"
};

struct IpoptOutcome {
  bool converged = false;   // Solve_Succeeded or Solved_To_Acceptable_Level
  bool infeasible = false;  // Infeasible_Problem_Detected
  std::string status;       // Ipopt's ApplicationReturnStatus, by name
  int iterations = 0;
  double seconds = 0;  // wall time of the solve
  double objective = 0;
  Eigen::VectorXd x;  // the final iterate (also when not converged)
};

IpoptOutcome solve_with_ipopt(const NlpProblem& problem, const IpoptSettings& settings = {});

}  // namespace yieldtrack
