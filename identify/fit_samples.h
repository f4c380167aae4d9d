// The measured rows a fit uses, and its data in the noise model's units:
//   z_i = ln y_i + theta_i  (relative noise),  z_i = y_i  (absolute noise),
// with theta_i = int_{t_0}^{t_i} D (identify/reactor_log.h). With
// FitOptions::samples = N > 0, each log contributes at most N measured rows,
// evenly spread (rows round(k (M - 1) / (N - 1)) of its M measured ones).
//
// Thread safety: pure functions and values; safe from any thread.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include <yieldtrack/identify/fit_spec.h>

namespace yieldtrack::identify_detail {

struct FitSamples {
  std::vector<std::vector<std::size_t>> rows;  // per experiment: indices into its log
  std::vector<std::vector<double>> tau;        // t_i - t_0 of those rows
  std::vector<double> horizon;                 // t_last - t_0 of each log
  Eigen::VectorXd data;                        // z, all experiments in order
  Eigen::VectorXd dilution_integral;           // theta_i at the same rows
  int count = 0;
};

FitSamples select_samples(const FitSpec& spec);

// int_{t_0}^{t_0 + tau} D for the log's zero-order hold (the last row's D beyond it).
double integrated_dilution(const ReactorLog& log, double tau);

}  // namespace yieldtrack::identify_detail
