// A reference from a table of samples, read from CSV (docs/tracking.md,
// "References from data"). The reference spec
//   {"type": "table", "path": "schedule.csv", "knots": n, "smoothing": lambda}
// names a CSV file (relative paths against the scenario's folder) whose header
// line names the columns t and y (in any order; other columns are ignored) and
// whose rows are samples; the fit is model/table_reference.h (table_fit).
// Errors are InputError naming the file, the row (line number, the header is
// row 1) and the column: a missing file, a non-numeric cell, t not increasing,
// y <= 0, fewer rows than the fit needs.
//
// Thread safety: the functions keep no state; safe to call from any thread.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/model/table_reference.h>

namespace yieldtrack::io {

// `field`: the JSON path of the spec's "path" key, used in every error.
std::shared_ptr<const TableReference> load_table_reference(const std::filesystem::path& file,
                                                           const TableFitOptions& options,
                                                           const std::string& field);

// The keys path, knots and smoothing of a spec being read by `r` (its "type" already read).
std::shared_ptr<const TableReference> parse_table_reference(ObjectReader& r,
                                                            const std::filesystem::path& base_dir);

// {"source", "points", "knot_spans", "smoothing", "max_abs_log_residual", "rms_log_residual"}
Json table_fit_to_json(const TableFit& fit);
// "fit of 41 rows of schedule.csv: 10 knot spans, smoothing 0; ln residual max 3e-05, rms 1e-05"
std::string table_fit_summary(const TableFit& fit);

}  // namespace yieldtrack::io
