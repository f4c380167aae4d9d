// yieldtrack as a library: plan a start-up transition y_ref: 1 -> 3 on a
// model, verify it in closed loop on the exact plant, print the certified rate.
//   yieldtrack_library_example MODEL.json
#include <cmath>
#include <iostream>

#include <yieldtrack/yieldtrack.h>

int main(int argc, char** argv) {
  using namespace yieldtrack;
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " MODEL.json\n";
    return 2;
  }
  try {
    const AgeModel model = io::load_model_file(argv[1]);
    const Equilibrium equilibrium = Equilibrium::compute(model);  // D* (LotkaSharpe)

    PlanRequest request;  // the fastest start-up with validity margin 0.05
    request.kind = PlanKind::kTransition;
    request.from = 1.0;
    request.to = 3.0;
    request.objective = PlanObjectiveType::kMinTime;
    request.margin = 0.05;
    const PlannedReference plan =
        plan_reference(request, equilibrium.dilution(), model.dilution_min, model.dilution_max);
    plan.summary.require_usable();  // throws with Ipopt's status otherwise
    std::cout << "planned: " << plan.summary.one_line() << "\n";

    // Closed loop (D_FF)-(D_CL) on the exact plant from x0 = x* (A3 holds).
    const AgeFunction x0 =
        AgeFunction::callable([&equilibrium](double a) { return equilibrium.profile(a); }, "x*(a)");
    ClosedLoopOptions simulation;
    simulation.horizon = 15.0;
    simulation.output_step = 0.05;
    const CharacteristicsPlant plant(equilibrium, x0, simulation.horizon);
    ControllerOptions controller;  // gamma = 2, l = [4, 8], z0 = [0, 0.5]
    const DilutionBounds bounds{model.dilution_min, model.dilution_max};
    const ClosedLoopResult run =
        simulate_closed_loop(plant, *plan.reference, controller, bounds, simulation);
    std::cout << "tracking: |ln(y/y_ref)| at t = " << run.t.back() << " is "
              << std::abs(run.log_error.back()) << "\n";

    // Theorem 1: the certified rate and what limits it.
    const ValidityReport validity = check_validity(*plan.reference, equilibrium.dilution(),
                                                   model.dilution_min, model.dilution_max);
    const Certificate certificate = compute_certificate(equilibrium, validity, controller.gains);
    std::cout << "certified rate L(y_ref) = " << certificate.rate << " (limited by "
              << certificate.binding << ")\n";
    return certificate.valid ? 0 : 1;
  } catch (const InputError& e) {
    std::cerr << "bad input: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "failed: " << e.what() << "\n";
    return 1;
  }
}
