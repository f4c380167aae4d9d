// Reactor logs in CSV (io/reactor_log_csv.h).
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yieldtrack/io/csv_cells.h>
#include <yieldtrack/io/reactor_log_csv.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::io {
namespace {

constexpr std::array<const char*, 3> kColumns{"t", "D", "y"};

class LogReader {
 public:
  LogReader(std::string source, std::string path) {
    log_.source = std::move(source);
    log_.path = std::move(path);
  }

  ReactorLog read(std::istream& in) {
    std::string line;
    if (!std::getline(in, line))
      throw error(1, "", "", "the file is empty; a header line t,D,y is needed");
    header(csv_cells(line));
    for (int number = 2; std::getline(in, line); ++number) {
      if (trimmed(line).empty()) continue;
      row(csv_cells(line), number);
    }
    return log_;
  }

 private:
  InputError error(int row, const std::string& column, const std::string& value,
                   const std::string& rule) const {
    return InputError(log_.path + ": " + log_.source + ", row " + std::to_string(row) +
                          (column.empty() ? "" : ", column " + column),
                      value, rule);
  }

  void header(const std::vector<std::string>& names) {
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      column_[c] = names.size();
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] != kColumns[c]) continue;
        if (column_[c] != names.size())
          throw error(1, kColumns[c], kColumns[c], "the column appears twice");
        column_[c] = i;
      }
      if (column_[c] == names.size()) {
        std::string found;
        for (const std::string& n : names) found += (found.empty() ? "" : ",") + n;
        throw error(1, kColumns[c], found,
                    std::string("the header line has no column ") + kColumns[c] +
                        " (it must name the columns t, D and y)");
      }
    }
  }

  void row(const std::vector<std::string>& cells, int number) {
    double values[3];
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      if (column_[c] >= cells.size())
        throw error(number, kColumns[c], "", "the row has no cell in this column");
      const std::string& text = cells[column_[c]];
      if (text.empty() && c == 2) {  // y: nothing measured
        values[c] = NAN;
        continue;
      }
      const std::optional<double> v = csv_number(text);
      if (!v) throw error(number, kColumns[c], "\"" + text + "\"", "must be a number");
      if (!std::isfinite(*v))
        throw error(number, kColumns[c], text,
                    c == 2 ? "a measured yield must be finite (leave the cell empty where "
                             "nothing was measured)"
                           : "must be finite");
      values[c] = *v;
    }
    log_.t.push_back(values[0]);
    log_.dilution.push_back(values[1]);
    log_.y.push_back(values[2]);
    log_.rows.push_back(number);
  }

  ReactorLog log_;
  std::size_t column_[3] = {0, 0, 0};
};

}  // namespace

ReactorLog read_reactor_log_csv(const std::filesystem::path& file, const std::string& source,
                                const std::string& path) {
  std::ifstream in(file);
  if (!in) throw InputError(path, "\"" + source + "\"", "file not found or not readable");
  return LogReader(source, path).read(in);
}

ReactorLog parse_reactor_log_csv(const std::string& text, const std::string& source,
                                 const std::string& path) {
  std::istringstream in(text);
  return LogReader(source, path).read(in);
}

std::string reactor_log_csv(const ReactorLog& log, const std::vector<CsvColumn>& extra) {
  std::string out = "t,D,y";
  for (const CsvColumn& c : extra) out += "," + c.name;
  out += "\n";
  for (std::size_t i = 0; i < log.size(); ++i) {
    out += format_number(log.t[i]) + "," + format_number(log.dilution[i]) + "," +
           (std::isnan(log.y[i]) ? "" : format_number(log.y[i]));
    for (const CsvColumn& c : extra) out += "," + format_number(c.values[i]);
    out += "\n";
  }
  return out;
}

}  // namespace yieldtrack::io
