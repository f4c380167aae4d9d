// Heat maps, histograms, metric-versus-parameter plots and grid maps of a sweep.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "study/heat_map.h"
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/report/plot.h>
#include <yieldtrack/study/sweep_figures.h>

namespace yieldtrack::study {

namespace {

std::string file_stem(const std::string& name) {
  std::string stem;
  for (char c : name) stem += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return stem;
}

// Metric values as numbers (booleans 0/1) with the case values, for cases that have them.
struct Points {
  std::vector<double> metric;
  std::vector<std::vector<Json>> values;
};

Points points(const std::vector<CaseResult>& cases, const std::string& metric) {
  Points p;
  for (const CaseResult& c : cases) {
    const auto it = c.metrics.find(metric);
    if (it == c.metrics.end() || !(it->is_number() || it->is_boolean())) continue;
    p.metric.push_back(it->is_boolean() ? (it->get<bool>() ? 1.0 : 0.0) : it->get<double>());
    p.values.push_back(c.values);
  }
  return p;
}

report::Figure single(report::Panel panel) {
  report::Figure f;
  f.panels = {std::move(panel)};
  return f;
}

// Counts in equal bins, drawn as a step outline.
report::Figure histogram(const std::string& metric, const std::vector<double>& values) {
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  double lo = *lo_it, hi = *hi_it;
  if (!(hi > lo)) lo -= 0.5, hi += 0.5;
  const int bins = std::clamp(static_cast<int>(std::sqrt(values.size())), 5, 40);
  std::vector<double> counts(bins, 0.0);
  for (double v : values)
    ++counts[std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins))];
  report::Series s;
  s.label = std::to_string(values.size()) + " cases";
  for (int b = 0; b < bins; ++b) {
    const double left = lo + (hi - lo) * b / bins, right = lo + (hi - lo) * (b + 1) / bins;
    s.x.insert(s.x.end(), {left, left, right});
    s.y.insert(s.y.end(), {b == 0 ? 0.0 : counts[b - 1], counts[b], counts[b]});
  }
  s.x.push_back(hi);
  s.y.push_back(0.0);
  report::Panel panel;
  panel.title = "Distribution of " + metric;
  panel.x_label = metric;
  panel.y_label = "cases";
  panel.series = {s};
  return single(panel);
}

// The metric against parameter j: one point per case (markers).
report::Figure versus(const std::string& metric, const std::string& parameter,
                      const std::vector<double>& x, const std::vector<double>& y) {
  report::Series s;
  s.label = metric;
  s.x = x;
  s.y = y;
  s.markers = true;
  report::Panel panel;
  panel.title = metric + " against " + parameter;
  panel.x_label = parameter;
  panel.y_label = metric;
  panel.series = {s};
  return single(panel);
}

// For a two-parameter grid: the metric against the first parameter, one line
// per value of the second.
report::Figure grid_map(const std::string& metric, const SweepSpec& spec, const Points& p) {
  std::map<double, report::Series> lines;
  for (std::size_t i = 0; i < p.metric.size(); ++i) {
    const double second = p.values[i][1].get<double>();
    report::Series& s = lines[second];
    s.label = spec.vary[1].path + " = " + p.values[i][1].dump();
    s.x.push_back(p.values[i][0].get<double>());
    s.y.push_back(p.metric[i]);
  }
  report::Panel panel;
  panel.title = metric + " over " + spec.vary[0].path + " x " + spec.vary[1].path;
  panel.x_label = spec.vary[0].path;
  panel.y_label = metric;
  for (auto& [value, s] : lines) {
    s.markers = true;
    panel.series.push_back(std::move(s));
  }
  return single(panel);
}

bool numeric_parameter(const Points& p, std::size_t j) {
  return std::all_of(p.values.begin(), p.values.end(),
                     [j](const std::vector<Json>& v) { return v[j].is_number(); });
}

bool two_numeric_grid(const SweepSpec& spec) {
  if (spec.design != Design::kGrid || spec.vary.size() != 2) return false;
  for (const Parameter& p : spec.vary)
    for (const Json& v : p.values)
      if (!v.is_number()) return false;
  return true;
}

std::vector<double> axis(const Parameter& p) {
  std::vector<double> values;
  for (const Json& v : p.values) values.push_back(v.get<double>());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::size_t position(const std::vector<double>& axis, const Json& value) {
  return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), value.get<double>()) -
                                  axis.begin());
}

// The metric over the grid: the first parameter across, the second up.
std::optional<HeatMap> heat_map(const std::string& metric, const SweepSpec& spec,
                                const std::vector<CaseResult>& cases) {
  HeatMap map{
      metric, spec.vary[0].path, spec.vary[1].path, axis(spec.vary[0]), axis(spec.vary[1]), {},
      false};
  map.cells.resize(map.x.size() * map.y.size());
  bool any = false;
  for (const CaseResult& c : cases) {
    const auto it = c.metrics.find(metric);
    if (it == c.metrics.end() || !(it->is_number() || it->is_boolean())) continue;
    map.yes_no = it->is_boolean();
    const double v = map.yes_no ? (it->get<bool>() ? 1.0 : 0.0) : it->get<double>();
    map.cells[position(map.y, c.values[1]) * map.x.size() + position(map.x, c.values[0])] = v;
    any = true;
  }
  if (!any) return std::nullopt;
  return map;
}

}  // namespace

std::vector<std::string> write_sweep_figures(const SweepSpec& spec,
                                             const std::vector<CaseResult>& cases,
                                             const std::filesystem::path& dir) {
  std::vector<std::string> files;
  const auto write = [&](const report::Figure& figure, const std::string& name) {
    report::write_svg(figure, dir / name);
    files.push_back(name);
  };
  if (two_numeric_grid(spec))
    for (const std::string& metric : metric_names(spec))
      if (const std::optional<HeatMap> map = heat_map(metric, spec, cases)) {
        const std::string name = "heat_" + file_stem(metric) + ".svg";
        io::write_file_atomically(dir / name, heat_map_svg(*map));
        files.push_back(name);
      }
  for (const std::string& metric : metric_names(spec)) {
    const Points p = points(cases, metric);
    if (p.metric.size() < 2) continue;
    write(histogram(metric, p.metric), "hist_" + file_stem(metric) + ".svg");
    for (std::size_t j = 0; j < spec.vary.size(); ++j) {
      if (!numeric_parameter(p, j)) continue;
      std::vector<double> x;
      for (const auto& v : p.values) x.push_back(v[j].get<double>());
      write(versus(metric, spec.vary[j].path, x, p.metric),
            file_stem(metric) + "_vs_" + file_stem(spec.vary[j].path) + ".svg");
    }
    if (spec.design == Design::kGrid && spec.vary.size() == 2 && numeric_parameter(p, 0) &&
        numeric_parameter(p, 1))
      write(grid_map(metric, spec, p), "grid_" + file_stem(metric) + ".svg");
  }
  return files;
}

}  // namespace yieldtrack::study
