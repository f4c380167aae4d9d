#include <algorithm>
#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/actuator.h>

namespace yieldtrack {

void validate_actuator(const ActuatorOptions& o) {
  if (!(o.slew > 0) || std::isnan(o.slew)) {
    throw InputError("actuator.slew", format_number(o.slew), "must be positive");
  }
  if (!(o.time_constant > 0) || !std::isfinite(o.time_constant)) {
    throw InputError("actuator.time_constant", format_number(o.time_constant), "must be positive");
  }
}

double actuator_rate(const ActuatorOptions& o, double command, double dilution) {
  if (!o.active()) return 0.0;
  return std::clamp((command - dilution) / o.time_constant, -o.slew, o.slew);
}

}  // namespace yieldtrack
