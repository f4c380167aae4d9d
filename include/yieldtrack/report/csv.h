// CSV export of series for spreadsheets (--csv): one header line,
// then one row per sample; numbers with 12 significant digits; columns must
// have equal lengths (InputError otherwise).
//
// Thread safety: a pure function; safe to call from any thread.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace yieldtrack::report {

using CsvColumn = std::pair<std::string, const std::vector<double>*>;

std::string csv_table(const std::vector<CsvColumn>& columns);

}  // namespace yieldtrack::report
