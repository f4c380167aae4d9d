#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <yieldtrack/io/csv_cells.h>
#include <yieldtrack/io/table_reference.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

// The samples of the file with the line number of each row.
struct Table {
  std::vector<double> t, y;
  std::vector<std::size_t> lines;
  std::size_t next_line = 2;  // the line a missing row would be on
};

class TableReader {
 public:
  TableReader(fs::path file, std::string field)
      : file_(std::move(file)), field_(std::move(field)) {}

  Table read() const {
    std::ifstream in(file_);
    if (!in) throw InputError(field_, file_.string(), "file not found or not readable");
    std::string line;
    if (!std::getline(in, line))
      throw error(1, "", "", "the file is empty; a header t,y is needed");
    const auto [t_column, y_column] = header(csv_cells(line));
    Table table;
    for (std::size_t number = 2; std::getline(in, line); ++number) {
      if (trimmed(line).empty()) continue;
      const std::vector<std::string> row = csv_cells(line);
      table.t.push_back(cell(row, t_column, number, "t"));
      table.y.push_back(cell(row, y_column, number, "y"));
      table.lines.push_back(number);
      table.next_line = number + 1;
    }
    return table;
  }

  InputError error(std::size_t line, const std::string& column, const std::string& value,
                   const std::string& rule) const {
    return InputError(field_ + ": " + file_.string() + ", row " + std::to_string(line) +
                          (column.empty() ? "" : ", column " + column),
                      value, rule);
  }

 private:
  std::pair<std::size_t, std::size_t> header(const std::vector<std::string>& names) const {
    auto find = [&](const std::string& name) {
      std::size_t found = names.size();
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] != name) continue;
        if (found != names.size()) throw error(1, name, name, "the column appears twice");
        found = i;
      }
      if (found == names.size())
        throw error(1, "", names.empty() ? "" : names.front() + ",...",
                    "the header line must name the columns t and y");
      return found;
    };
    return {find("t"), find("y")};
  }

  double cell(const std::vector<std::string>& row, std::size_t column, std::size_t line,
              const std::string& name) const {
    if (column >= row.size()) throw error(line, name, "", "the row has no cell in this column");
    const std::string& text = row[column];
    const std::optional<double> value = csv_number(text);
    if (!value) throw error(line, name, "\"" + text + "\"", "must be a number");
    return *value;
  }

  fs::path file_;
  std::string field_;
};

}  // namespace

std::shared_ptr<const TableReference> load_table_reference(const fs::path& file,
                                                           const TableFitOptions& options,
                                                           const std::string& field) {
  const TableReader reader(file, field);
  const Table table = reader.read();
  const std::size_t needed =
      static_cast<std::size_t>(options.intervals.value_or(1)) + 3;  // cubic: n + 3 coefficients
  if (auto d = find_table_defect(table.t, table.y, needed)) {
    const bool missing = d->index >= table.lines.size();
    const std::vector<double>& column = d->column == "t" ? table.t : table.y;
    throw reader.error(missing ? table.next_line : table.lines[d->index], d->column,
                       missing ? "" : format_number(column[d->index]), d->rule);
  }
  try {
    return fit_table_reference(table.t, table.y, options, file.filename().string());
  } catch (const InputError& e) {
    throw InputError(field + ": " + file.string() + " (" + e.field() + ")", e.value(), e.rule());
  }
}

std::shared_ptr<const TableReference> parse_table_reference(ObjectReader& r,
                                                            const fs::path& base_dir) {
  const fs::path file = r.required_string("path");
  TableFitOptions options;
  if (r.has("knots")) {
    options.intervals = r.optional_int("knots", 1);
    if (*options.intervals < 1)
      throw InputError(r.child_path("knots"), std::to_string(*options.intervals),
                       "must be >= 1 knot span");
  }
  options.smoothing =
      require_nonnegative(r.optional_number("smoothing", 0.0), r.child_path("smoothing"));
  return load_table_reference(file.is_absolute() ? file : base_dir / file, options,
                              r.child_path("path"));
}

Json table_fit_to_json(const TableFit& fit) {
  return {{"source", fit.source},
          {"points", fit.points},
          {"knot_spans", fit.intervals},
          {"smoothing", fit.smoothing},
          {"max_abs_log_residual", fit.max_abs_log_residual},
          {"rms_log_residual", fit.rms_log_residual}};
}

std::string table_fit_summary(const TableFit& fit) {
  char line[256];
  std::snprintf(line, sizeof line,
                "fit of %d rows of %s: %d knot spans, smoothing %.4g; ln residual max %.2g, rms "
                "%.2g",
                fit.points, fit.source.c_str(), fit.intervals, fit.smoothing,
                fit.max_abs_log_residual, fit.rms_log_residual);
  return line;
}

}  // namespace yieldtrack::io
