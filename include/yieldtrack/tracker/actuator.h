// The pump between the controller and the plant. Without a slew limit the
// plant receives the command D_c(t) itself. With one, the applied dilution D is
// a state that follows the command at a bounded rate:
//   D' = clamp((D_c - D) / tau, -slew, slew),   D(0) = D_c(0),
// tau = time_constant (the pump's own response time, small): a pump cannot jump.
// Thread-safety: a value type; actuator_rate is a pure function.
#pragma once

#include <limits>

namespace yieldtrack {

struct ActuatorOptions {
  double slew = std::numeric_limits<double>::infinity();  // max |dD/dt|; infinite = ideal pump
  double time_constant = 0.01;                            // tau

  bool active() const { return slew < std::numeric_limits<double>::infinity(); }
};

// InputError ("actuator.slew", "actuator.time_constant") unless both > 0.
void validate_actuator(const ActuatorOptions& options);

double actuator_rate(const ActuatorOptions& options, double command, double dilution);  // D'

}  // namespace yieldtrack
