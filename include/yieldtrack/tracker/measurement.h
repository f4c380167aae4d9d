// The sensor between the plant and the controller: the controller sees
//   ln y_m(t) = ln y(t - delay) + sigma eps_k,   eps_k ~ N(0, 1) independent,
// noise drawn once per sampling instant t_k = kT (a noisy probe is read at
// discrete times, so noise needs sampled data: controller.sample_period > 0).
// sigma = relative_sd: log-normal, y_m = y(t - delay) e^{sigma eps}, relative
// standard deviation ~ sigma for small sigma, and y_m > 0 always. The
// controller compares a late reading with the reference at the sampling time of
// the reading, e_m = ln y_m - ln y_ref(t - delay). Before t = delay it sees y(0)
// (the plant held at x0 before the run). Tracking metrics are always computed
// against the noise-free truth y(t).
// Thread-safety: MeasurementOptions is a value; a NoiseSequence is mutable and
// belongs to one run (not shareable between threads).
#pragma once

#include <cstdint>
#include <random>

namespace yieldtrack {

struct MeasurementOptions {
  double relative_sd = 0.0;  // sigma; 0 = noise-free sensor
  std::uint64_t seed = 1;    // the run's own generator starts from this seed
  double delay = 0.0;        // time between taking a sample and the controller seeing it

  bool noisy() const { return relative_sd > 0; }
};

// InputError ("measurement.noise.relative_sd", "measurement.delay") for
// negative or non-finite values, or noise without sampled data.
void validate_measurement(const MeasurementOptions& options, double sample_period);

// Standard normal numbers reproducible from the seed on every platform:
// std::mt19937_64 (its output sequence is fixed by the C++ standard) and the
// Box-Muller transform written out (std::normal_distribution is not portable).
class NoiseSequence {
 public:
  explicit NoiseSequence(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  double uniform();  // in (0, 1]
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace yieldtrack
