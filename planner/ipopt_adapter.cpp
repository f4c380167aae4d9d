#include "planner/ipopt_adapter.h"

// Ipopt's headers from pkg-config's include directory: coin/ (Ipopt 3.11,
// Debian 12) or coin-or/ (Ipopt >= 3.13) is on the include path itself.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <mutex>

#include <yieldtrack/model/errors.h>

namespace yieldtrack {

namespace {

using Ipopt::Index;
using Ipopt::Number;

std::string status_name(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Status";
}

void copy_out(const Eigen::VectorXd& v, Number* out) {
  for (Index i = 0; i < v.size(); ++i) out[i] = v[i];
}

Eigen::VectorXd copy_in(const Number* in, Index n) {
  return Eigen::Map<const Eigen::VectorXd>(in, n);
}

// Ipopt's view of an NlpProblem: array copies only.
class Adapter : public Ipopt::TNLP {
 public:
  explicit Adapter(const NlpProblem& problem) : problem_(problem) {}
  Eigen::VectorXd solution;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac_g = static_cast<Index>(problem_.jacobian_pattern().size());
    nnz_h_lag = static_cast<Index>(problem_.hessian_pattern().size());
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    copy_out(problem_.variable_lower(), x_l), copy_out(problem_.variable_upper(), x_u);
    copy_out(problem_.constraint_lower(), g_l), copy_out(problem_.constraint_upper(), g_u);
    return true;
  }
  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) copy_out(problem_.starting_point(), x);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    value = problem_.objective(copy_in(x, n));
    return std::isfinite(value);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    copy_out(problem_.gradient(copy_in(x, n)), grad);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    copy_out(problem_.constraints(copy_in(x, n)), g);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) return fill_pattern(problem_.jacobian_pattern(), rows, cols);
    copy_out(problem_.jacobian_values(copy_in(x, n)), values);
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number sigma, Index m, const Number* lambda, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) return fill_pattern(problem_.hessian_pattern(), rows, cols);
    copy_out(problem_.hessian_values(copy_in(x, n), sigma, copy_in(lambda, m)), values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution = copy_in(x, n);
  }

 private:
  static bool fill_pattern(const SparsityPattern& pattern, Index* rows, Index* cols) {
    for (std::size_t i = 0; i < pattern.size(); ++i)
      rows[i] = pattern[i].first, cols[i] = pattern[i].second;
    return true;
  }
  const NlpProblem& problem_;
};

// The one lock every Ipopt solve of the library holds: Ipopt runs over the
// sequential MUMPS, whose Fortran state is global (two solves at once crash).
std::mutex& ipopt_lock() {
  static std::mutex lock;
  return lock;
}

}  // namespace

IpoptOutcome solve_with_ipopt(const NlpProblem& problem, const IpoptSettings& settings) {
  // Held until the application (and MUMPS with it) is destroyed on return.
  const std::lock_guard<std::mutex> serialised(ipopt_lock());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto options = app->Options();
  options->SetStringValue("sb", "yes");  // no banner
  options->SetIntegerValue("print_level", settings.print_level);
  options->SetNumericValue("tol", settings.tolerance);
  options->SetNumericValue("constr_viol_tol", settings.constraint_tolerance);
  options->SetIntegerValue("max_iter", settings.max_iterations);
  options->SetStringValue("derivative_test", settings.derivative_test);
  options->SetIntegerValue("min_refinement_steps", settings.min_refinement_steps);
  options->SetNumericValue("constr_mult_init_max", settings.constraint_multiplier_init_max);
  options->SetIntegerValue("mumps_pivot_order", settings.mumps_pivot_order);
  options->SetNumericValue("mu_init", settings.barrier_init);
  options->SetIntegerValue("mumps_mem_percent", settings.mumps_mem_percent);
  if (!settings.output_file.empty()) {
    options->SetStringValue("output_file", settings.output_file);
    options->SetIntegerValue("file_print_level", settings.file_print_level);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw NumericalError("Ipopt could not be initialised");

  Ipopt::SmartPtr<Adapter> adapter = new Adapter(problem);
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
  const auto stop = std::chrono::steady_clock::now();

  IpoptOutcome outcome;
  outcome.status = status_name(status);
  outcome.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  outcome.infeasible = status == Ipopt::Infeasible_Problem_Detected;
  outcome.seconds = std::chrono::duration<double>(stop - start).count();
  if (Ipopt::IsValid(app->Statistics())) {
    outcome.iterations = app->Statistics()->IterationCount();
    outcome.objective = app->Statistics()->FinalObjective();
  }
  outcome.x = adapter->solution.size() > 0 ? adapter->solution : problem.starting_point();
  return outcome;
}

}  // namespace yieldtrack
