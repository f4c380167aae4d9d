// The rows and data of a fit (identify/fit_samples.h).
#include "identify/fit_samples.h"

#include <algorithm>
#include <cmath>

namespace yieldtrack::identify_detail {
namespace {

std::vector<std::size_t> evenly_spread(const std::vector<std::size_t>& measured, int samples) {
  const std::size_t m = measured.size();
  if (samples <= 0 || static_cast<std::size_t>(samples) >= m) return measured;
  if (samples == 1) return {measured.front()};
  std::vector<std::size_t> chosen;
  for (int k = 0; k < samples; ++k)
    chosen.push_back(measured[static_cast<std::size_t>(
        std::lround(static_cast<double>(k) * (m - 1) / (samples - 1)))]);
  return chosen;
}

}  // namespace

double integrated_dilution(const ReactorLog& log, double tau) {
  const double t = log.t.front() + tau;
  double sum = 0;
  for (std::size_t j = 0; j + 1 < log.size() && log.t[j] < t; ++j)
    sum += log.dilution[j] * (std::min(t, log.t[j + 1]) - log.t[j]);
  if (t > log.t.back()) sum += log.dilution.back() * (t - log.t.back());
  return sum;
}

FitSamples select_samples(const FitSpec& spec) {
  FitSamples s;
  std::vector<double> data, theta;
  for (const Experiment& e : spec.experiments) {
    const ReactorLog& log = e.log;
    const std::vector<double> integral = cumulative_dilution(log);
    const std::vector<std::size_t> rows = evenly_spread(log.measured(), spec.options.samples);
    std::vector<double> tau;
    for (std::size_t i : rows) {
      tau.push_back(log.t[i] - log.t.front());
      theta.push_back(integral[i]);
      data.push_back(spec.noise == NoiseModel::kRelative ? std::log(log.y[i]) + integral[i]
                                                         : log.y[i]);
    }
    s.rows.push_back(rows);
    s.tau.push_back(tau);
    s.horizon.push_back(log.t.back() - log.t.front());
    s.count += static_cast<int>(rows.size());
  }
  s.data = Eigen::Map<Eigen::VectorXd>(data.data(), static_cast<Eigen::Index>(data.size()));
  s.dilution_integral =
      Eigen::Map<Eigen::VectorXd>(theta.data(), static_cast<Eigen::Index>(theta.size()));
  return s;
}

}  // namespace yieldtrack::identify_detail
