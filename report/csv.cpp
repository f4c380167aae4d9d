#include <cstdio>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/report/csv.h>

namespace yieldtrack::report {

std::string csv_table(const std::vector<CsvColumn>& columns) {
  if (columns.empty()) throw InputError("csv", "", "needs at least one column");
  const std::size_t rows = columns.front().second->size();
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].second->size() != rows) {
      throw InputError("csv." + columns[c].first, std::to_string(columns[c].second->size()),
                       "every column needs " + std::to_string(rows) + " values");
    }
    out += (c ? "," : "") + columns[c].first;
  }
  out += "\n";
  char buffer[40];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::snprintf(buffer, sizeof buffer, "%.12g", (*columns[c].second)[r]);
      if (c) out += ',';
      out += buffer;
    }
    out += '\n';
  }
  return out;
}

}  // namespace yieldtrack::report
