// Reactor logs in CSV, the data of `yieldtrack fit` (docs/fit.md):
//   t,D,y
//   0,0.8,1.02
//   0.5,0.8,
//   1,1.2,1.31
// A header line names at least the columns t, D and y, in any order; other
// columns are ignored; blank lines are skipped. t and D are numbers in every
// row, y a number or empty (nothing measured). Rows are numbered as lines of
// the file (the header is row 1), and every error names the file, the row and
// the column: "data: run1.csv, row 5, column y = -0.3: ...". The rules of the
// values themselves (t increasing, D within the bounds, y > 0) are
// check_reactor_log's (identify/reactor_log.h).
//
// Thread safety: the functions keep no state; safe to call from any thread.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yieldtrack/identify/reactor_log.h>

namespace yieldtrack::io {

// `source`: the file as the user wrote it (messages, the result's "source");
// `path`: the JSON path that names it ("data", "data[1].path").
ReactorLog read_reactor_log_csv(const std::filesystem::path& file, const std::string& source,
                                const std::string& path);
ReactorLog parse_reactor_log_csv(const std::string& text, const std::string& source,
                                 const std::string& path);

// The CSV text of a log: t,D,y (y empty where NaN), then the extra columns
// (name, one value per row). Numbers in the shortest form that round-trips.
struct CsvColumn {
  std::string name;
  std::vector<double> values;
};
std::string reactor_log_csv(const ReactorLog& log, const std::vector<CsvColumn>& extra = {});

}  // namespace yieldtrack::io
