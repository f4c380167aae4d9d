#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/controller.h>
#include <yieldtrack/tracker/open_loop.h>

namespace yieldtrack {

AgeFunction reference_dilution(ReferencePtr reference, double planning_dilution) {
  return AgeFunction::callable(
      [reference, planning_dilution](double t) {
        return planning_dilution - reference->log_derivative(t);
      },
      "D* - y_ref'/y_ref (D* = " + format_number(planning_dilution) + ")");
}

ControllerOptions resolve_open_loop(const ControllerOptions& controller, ReferencePtr reference,
                                    double planning_dilution) {
  ControllerOptions out = controller;
  if (out.open_loop && out.open_loop->from_reference) {
    out.open_loop->dilution = reference_dilution(std::move(reference), planning_dilution);
  }
  return out;
}

}  // namespace yieldtrack
