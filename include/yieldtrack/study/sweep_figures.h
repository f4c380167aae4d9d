// The figures of a sweep (SVG), written beside summary.md:
//   heat_<metric>.svg              for a grid over two numeric parameters, a
//                                  heat map of each metric (the first parameter
//                                  across, the second up; study/heat_map.h);
//   hist_<metric>.svg              a histogram of each numeric metric;
//   <metric>_vs_<parameter>.svg    each metric against each varied parameter;
//   grid_<metric>.svg              for a grid over two parameters, the metric
//                                  against the first, one line of points per
//                                  value of the second.
// The others are drawn with report/plot.h.
// Names use the metric's and parameter's paths with '.' and '[' ']' as '_'.
//
// Thread safety: safe to call from any thread (figure drawing is serialised
// by report/plot.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yieldtrack/study/case_runner.h>

namespace yieldtrack::study {

// Writes the figures into `dir` and returns their file names.
std::vector<std::string> write_sweep_figures(const SweepSpec& spec,
                                             const std::vector<CaseResult>& cases,
                                             const std::filesystem::path& dir);

}  // namespace yieldtrack::study
