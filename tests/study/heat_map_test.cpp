// The heat maps of a two-parameter grid, read back from the SVG: every cell
// sits at the column and row whose axis labels are its case's parameter
// values in cases.csv, shows that case's metric from cases.csv (n/a for a
// failed case), and the colours brighten as the value grows (viridis has
// increasing luminance). The grid's values are given unsorted.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "tests/study/sweep_fixtures.h"
#include <yieldtrack/model/number_text.h>
#include <yieldtrack/study/sweep.h>

namespace yieldtrack::study {
namespace {

namespace fs = std::filesystem;

std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return "";
  const std::size_t start = at + name.size() + 3;
  return tag.substr(start, tag.find('"', start) - start);
}

// The elements of `svg` with class `cls`: their tag text and their content.
std::vector<std::pair<std::string, std::string>> elements(const std::string& svg,
                                                          const std::string& cls) {
  std::vector<std::pair<std::string, std::string>> found;
  const std::string key = "class=\"" + cls + "\"";
  for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    const std::size_t open = svg.rfind('<', at), close = svg.find('>', at);
    const std::size_t end = svg.find('<', close);
    found.emplace_back(svg.substr(open, close - open), svg.substr(close + 1, end - close - 1));
  }
  return found;
}

// One CSV line (RFC 4180 quoting, no line breaks inside fields).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      fields.back() += line[++i];
    else if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

// cases.csv as rows of column name -> text.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::stringstream in(testing::read_text(file));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

double luminance(const std::string& hex) {
  const auto channel = [&](int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16); };
  return 0.2126 * channel(0) + 0.7152 * channel(1) + 0.0722 * channel(2);
}

// Checks heat_<metric>.svg against cases.csv; `expected` is the label a
// case's CSV text of the metric should show.
void check_heat_map(const fs::path& dir, const std::string& metric,
                    const std::function<std::string(const std::string&)>& expected,
                    bool varies = true) {
  const std::string svg = testing::read_text(dir / ("heat_" + metric + ".svg"));
  ASSERT_FALSE(svg.empty()) << metric;
  std::map<int, double> column_value, row_value;  // cell centre -> axis label
  for (const auto& [tag, text] : elements(svg, "x-tick"))
    column_value[std::stoi(attribute(tag, "x"))] = std::stod(text);
  for (const auto& [tag, text] : elements(svg, "y-tick"))
    row_value[std::stoi(attribute(tag, "y"))] = std::stod(text);
  const auto cells = elements(svg, "cell"), labels = elements(svg, "cell-label");
  const auto rows = read_csv(dir / "cases.csv");
  ASSERT_EQ(cells.size(), rows.size()) << metric;
  ASSERT_EQ(labels.size(), rows.size()) << metric;
  std::vector<std::pair<double, std::string>> coloured;  // value, fill
  std::set<std::string> seen;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string& tag = cells[i].first;
    const int x = std::stoi(attribute(tag, "x")) + std::stoi(attribute(tag, "width")) / 2;
    const int y = std::stoi(attribute(tag, "y")) + std::stoi(attribute(tag, "height")) / 2 + 4;
    ASSERT_TRUE(column_value.count(x) && row_value.count(y)) << tag;
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto& r) {
      return std::stod(r.at("controller.gamma")) == column_value[x] &&
             std::stod(r.at("controller.observer_gains[0]")) == row_value[y];
    });
    ASSERT_NE(row, rows.end()) << tag;
    EXPECT_TRUE(seen.insert(row->at("case")).second) << "case " << row->at("case") << " twice";
    const std::string text = row->at(metric);
    EXPECT_EQ(labels[i].second, text.empty() ? "n/a" : expected(text)) << metric << " " << tag;
    if (!text.empty())
      coloured.emplace_back(text == "true"    ? 1.0
                            : text == "false" ? 0.0
                                              : std::stod(text),
                            attribute(tag, "fill"));
  }
  std::sort(coloured.begin(), coloured.end());
  ASSERT_GE(coloured.size(), 2u);
  if (varies) {
    EXPECT_LT(coloured.front().first, coloured.back().first) << metric;
  }
  for (std::size_t i = 1; i < coloured.size(); ++i)
    if (coloured[i].first > coloured[i - 1].first) {
      EXPECT_GT(luminance(coloured[i].second), luminance(coloured[i - 1].second))
          << metric << " " << coloured[i - 1].first << " -> " << coloured[i].first;
    }
}

TEST(SweepHeatMap, CellsShowTheCasesOfCasesCsvAtTheirParameterValues) {
  Json json = Json::parse(R"({"vary": [
      {"path": "controller.gamma", "values": [4, 1, -1, 2]},
      {"path": "controller.observer_gains[0]", "values": [6, 2, 3]}]})");
  json["base"] = testing::small_scenario();
  const SweepSpec spec = parse_sweep_spec(json, ".");
  testing::ScratchDir dir("sweep_heat_map");
  SweepOptions options;
  options.out_dir = dir.path;
  options.threads = 2;
  const SweepSummary summary = run_sweep(spec, options);
  EXPECT_EQ(summary.by_status.at("input_error"), 3);  // gamma = -1
  check_heat_map(dir.path, "settling_time_1_percent",
                 [](const std::string& v) { return significant(std::stod(v), 4); });
  check_heat_map(dir.path, "max_abs_log_error",
                 [](const std::string& v) { return significant(std::stod(v), 4); });
  check_heat_map(
      dir.path, "converged", [](const std::string& v) { return v == "true" ? "yes" : "no"; },
      false);
  const std::string md = testing::read_text(dir.path / "summary.md");
  EXPECT_NE(md.find("![heat_settling_time_1_percent.svg](heat_settling_time_1_percent.svg)"),
            std::string::npos);
}

}  // namespace
}  // namespace yieldtrack::study
