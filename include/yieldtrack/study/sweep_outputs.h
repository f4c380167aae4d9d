// The files of a finished sweep, from its cases in case order:
//   cases.csv     one row per case: case, one column per varied parameter
//                 (named by its path; JSON text for non-numbers), status,
//                 message and the metrics (study/case_runner.h);
//   summary.json  counts by status; per metric its count, min, quantiles
//                 (5, 25, 50, 75, 95 %), max, mean and the worst cases with
//                 their parameters; "certified" (certify: cases with a VALID
//                 certificate) and "certified_over_box" (a base with a box:
//                 cases certified on every plant of its sample);
//   summary.md    the same for people, with the figures: a histogram per
//                 metric, each metric against each varied parameter, and for
//                 a two-parameter grid a heat map per metric.
// Numbers are written as the shortest text that reads back to the same
// double, so the files are byte-identical for identical results.
//
// Thread safety: pure functions of their arguments (the writer writes only
// into `dir`); safe to call from any thread.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yieldtrack/study/case_runner.h>

namespace yieldtrack::study {

// The cases whose certificate is VALID on every plant of the box's sample
// (robust_certified = robust_plants).
long certified_over_box(const std::vector<CaseResult>& cases);

std::string cases_csv(const SweepSpec& spec, const std::vector<CaseResult>& cases);
Json sweep_summary_json(const SweepSpec& spec, const std::vector<CaseResult>& cases);
std::string sweep_summary_markdown(const SweepSpec& spec, const std::vector<CaseResult>& cases,
                                   const std::vector<std::string>& figures);

// Writes the files (each atomically) and returns their names.
std::vector<std::string> write_sweep_outputs(const SweepSpec& spec,
                                             const std::vector<CaseResult>& cases,
                                             const std::filesystem::path& dir, bool figures);

}  // namespace yieldtrack::study
