// The thin bridge from an NlpProblem (planner/nlp_problem.h) to Ipopt's TNLP:
// it copies bounds, values and derivatives, sets the options and reports the
// solver's status. All the mathematics lives in the NlpProblem.
//
// Thread safety: solve_with_ipopt may be called from any thread; every solve
// holds one library-wide lock (Ipopt over the sequential MUMPS is not
// thread-safe), so concurrent solves run one after the other.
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
  // Cheaper linear algebra, same solutions (docs/planner.md, "Solver options"):
  // every MUMPS call costs about 0.3 M instructions of fixed overhead.
  int min_refinement_steps = 0;  // "min_refinement_steps" (Ipopt: 1); refines when needed
  double constraint_multiplier_init_max = 0;  // "constr_mult_init_max" (Ipopt: 1000; 0: y0 = 0)
  int mumps_pivot_order = 4;                  // "mumps_pivot_order" (Ipopt: 7 automatic; 4 PORD)
  double barrier_init = 0.1;                  // "mu_init" (Ipopt's default)
  // Fewer pages touched, same numbers: MUMPS's workspace is its own estimate plus
  // this percentage (Ipopt: 1000); a factorisation that runs short is redone
  // with twice the percentage (Ipopt's own retry).
  int mumps_mem_percent = 100;  // "mumps_mem_percent"
  // KKT systems of at most this many unknowns are factorised dense by LAPACK
  // instead of MUMPS (planner/dense_kkt.h; 0: all by MUMPS). Only where the
  // module links Ipopt from its archives (YIELDTRACK_STATIC_IPOPT).
  int dense_kkt_limit = 160;
};

struct IpoptOutcome {
  bool converged = false;   // Solve_Succeeded or Solved_To_Acceptable_Level
  bool infeasible = false;  // Infeasible_Problem_Detected
  std::string status;       // Ipopt's ApplicationReturnStatus, by name
  int iterations = 0;
  double seconds = 0;  // wall time of the solve
  double objective = 0;
  Eigen::VectorXd x;  // the final iterate (also when not converged)
  std::string error;  // set by the module entry point when the solve threw; the loader throws it
  // Factorisations of the KKT system, dense and by MUMPS; -1 when not counted
  // (a module linked with the shared Ipopt, where MUMPS does them all).
  int dense_factorisations = -1;
  int mumps_factorisations = -1;
};

IpoptOutcome solve_with_ipopt(const NlpProblem& problem, const IpoptSettings& settings = {});

}  // namespace yieldtrack
