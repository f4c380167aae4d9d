// The rules of PlanOptions (Ipopt's settings for plan_reference): what Ipopt can run with.
#include <cmath>
#include <string>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/planner/planner.h>

namespace yieldtrack {

void validate(const PlanOptions& options) {
  if (!(options.tolerance >= 1e-14 && options.tolerance < 1))
    throw InputError("tolerance", format_number(options.tolerance),
                     "must be a number in [1e-14, 1) (Ipopt's convergence tolerance)");
  if (options.max_iterations < 1 || options.max_iterations > 100000)
    throw InputError("max_iterations", std::to_string(options.max_iterations),
                     "must be a whole number in [1, 100000]");
  if (options.print_level < 0 || options.print_level > 12)
    throw InputError("print_level", std::to_string(options.print_level),
                     "must be a whole number in [0, 12]");
  const std::string& test = options.derivative_test;
  if (test != "none" && test != "first-order" && test != "second-order")
    throw InputError("derivative_test", test, "must be none, first-order or second-order");
}

}  // namespace yieldtrack
