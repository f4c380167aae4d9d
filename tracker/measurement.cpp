#include <cmath>
#include <numbers>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/measurement.h>

namespace yieldtrack {

void validate_measurement(const MeasurementOptions& o, double sample_period) {
  if (!std::isfinite(o.relative_sd) || o.relative_sd < 0 || o.relative_sd > 1) {
    throw InputError("measurement.noise.relative_sd", format_number(o.relative_sd),
                     "must be in [0, 1]");
  }
  if (o.noisy() && !(sample_period > 0)) {
    throw InputError("measurement.noise", format_number(o.relative_sd),
                     "a noisy sensor is read at sampling instants: set measurement.sample_period "
                     "> 0");
  }
  if (!std::isfinite(o.delay) || o.delay < 0) {
    throw InputError("measurement.delay", format_number(o.delay), "must be >= 0");
  }
}

double NoiseSequence::uniform() { return (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53; }

double NoiseSequence::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double radius = std::sqrt(-2.0 * std::log(uniform()));
  double angle = 2.0 * std::numbers::pi * uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

}  // namespace yieldtrack
