// The cells of one line of a CSV file as yieldtrack's CSV readers take it:
// comma separated, each cell trimmed of blanks (space, tab, CR), a trailing
// comma an empty last cell. No quoting: cells are numbers and column names.
//
// Thread safety: pure functions; safe from any thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace yieldtrack::io {

std::string trimmed(const std::string& text);
std::vector<std::string> csv_cells(const std::string& line);
// The number a whole cell spells (strtod: "1.5", "2e-3", "nan", "inf"), or
// nothing when the cell is empty or holds anything else or overflows.
std::optional<double> csv_number(const std::string& cell);

}  // namespace yieldtrack::io
