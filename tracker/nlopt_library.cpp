// NLopt opened at its first use instead of at process start.
//
// Only the certificate's observer bound and the gain tuning optimise with
// NLopt (through nlopt.hpp, which calls NLopt's C functions below); loading
// libnlopt.so with every program cost each command about 0.4 ms of start-up
// on the reference machine. The library is therefore not linked: these
// definitions of the C functions nlopt.hpp uses forward each call to the
// function of the same name in libnlopt (model/module_loader.h,
// library_symbol), opened at the first call. They are hidden, so a process
// that also links NLopt directly keeps its own.
//
// Thread safety: as NLopt's own functions (library_symbol may be called
// concurrently).
#include <yieldtrack/model/module_loader.h>

#pragma GCC visibility push(hidden)
#include <nlopt.h>

namespace {

// Calls NLopt's function `name`, of the type of our definition Self, found once.
template <auto Self, class... Arguments>
auto forward(const char* name, Arguments... arguments) {
  using Function = decltype(Self);
  static const auto real =
      reinterpret_cast<Function>(yieldtrack::library_symbol(YIELDTRACK_NLOPT_SONAME, name));
  return real(arguments...);
}

}  // namespace

extern "C" {

nlopt_opt nlopt_create(nlopt_algorithm algorithm, unsigned n) {
  return forward<&nlopt_create>("nlopt_create", algorithm, n);
}
void nlopt_destroy(nlopt_opt opt) { return forward<&nlopt_destroy>("nlopt_destroy", opt); }
unsigned nlopt_get_dimension(const nlopt_opt opt) {
  return forward<&nlopt_get_dimension>("nlopt_get_dimension", opt);
}
const char* nlopt_get_errmsg(nlopt_opt opt) {
  return forward<&nlopt_get_errmsg>("nlopt_get_errmsg", opt);
}
nlopt_result nlopt_optimize(nlopt_opt opt, double* x, double* value) {
  return forward<&nlopt_optimize>("nlopt_optimize", opt, x, value);
}
nlopt_result nlopt_set_min_objective(nlopt_opt opt, nlopt_func f, void* data) {
  return forward<&nlopt_set_min_objective>("nlopt_set_min_objective", opt, f, data);
}
nlopt_result nlopt_set_max_objective(nlopt_opt opt, nlopt_func f, void* data) {
  return forward<&nlopt_set_max_objective>("nlopt_set_max_objective", opt, f, data);
}
nlopt_result nlopt_add_inequality_constraint(nlopt_opt opt, nlopt_func fc, void* data, double tol) {
  return forward<&nlopt_add_inequality_constraint>("nlopt_add_inequality_constraint", opt, fc, data,
                                                   tol);
}
nlopt_result nlopt_set_lower_bounds(nlopt_opt opt, const double* lb) {
  return forward<&nlopt_set_lower_bounds>("nlopt_set_lower_bounds", opt, lb);
}
nlopt_result nlopt_set_upper_bounds(nlopt_opt opt, const double* ub) {
  return forward<&nlopt_set_upper_bounds>("nlopt_set_upper_bounds", opt, ub);
}
nlopt_result nlopt_set_xtol_rel(nlopt_opt opt, double tol) {
  return forward<&nlopt_set_xtol_rel>("nlopt_set_xtol_rel", opt, tol);
}
nlopt_result nlopt_set_ftol_rel(nlopt_opt opt, double tol) {
  return forward<&nlopt_set_ftol_rel>("nlopt_set_ftol_rel", opt, tol);
}
nlopt_result nlopt_set_maxeval(nlopt_opt opt, int maxeval) {
  return forward<&nlopt_set_maxeval>("nlopt_set_maxeval", opt, maxeval);
}
nlopt_result nlopt_set_force_stop(nlopt_opt opt, int value) {
  return forward<&nlopt_set_force_stop>("nlopt_set_force_stop", opt, value);
}
nlopt_result nlopt_set_initial_step(nlopt_opt opt, const double* dx) {
  return forward<&nlopt_set_initial_step>("nlopt_set_initial_step", opt, dx);
}
nlopt_result nlopt_set_initial_step1(nlopt_opt opt, double dx) {
  return forward<&nlopt_set_initial_step1>("nlopt_set_initial_step1", opt, dx);
}
void nlopt_set_munge(nlopt_opt opt, nlopt_munge munge_destroy, nlopt_munge munge_copy) {
  return forward<&nlopt_set_munge>("nlopt_set_munge", opt, munge_destroy, munge_copy);
}

}  // extern "C"

#pragma GCC visibility pop
