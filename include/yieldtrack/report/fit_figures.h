// The figures of `yieldtrack fit --plots DIR` (docs/fit.md), from one FitResult:
//   fit.svg        per log: the measured y, the fitted y and its 95 % band
//                  (g +- t_{0.975} sqrt(J C J^T), identify/fit.h);
//   residuals.svg  the residuals against t (ln y - ln yhat for relative noise);
//   profiles.svg   per estimate: the profile likelihood Delta(v) with the
//                  threshold t_{0.975, n-p}^2, and the quadratic ((v - estimate)/SE)^2
//                  that the interval_95 assumes.
// Axes carry the model's units (model/units.h).
//
// Thread safety: pure builders; writing: report/plot.h.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yieldtrack/identify/fit.h>
#include <yieldtrack/report/plot.h>

namespace yieldtrack::report {

// The names of the files write_fit_figures writes.
std::vector<std::string> fit_figure_names();

Figure fit_data_figure(const FitResult& result);
Figure fit_residual_figure(const FitResult& result);
Figure fit_profile_figure(const FitResult& result);  // no panels when no profile was computed

// Writes the figures into `dir` (created if missing); returns the files written.
std::vector<std::filesystem::path> write_fit_figures(const FitResult& result,
                                                     const std::filesystem::path& dir);

}  // namespace yieldtrack::report
