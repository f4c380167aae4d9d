// cases.csv, summary.json and summary.md of a sweep.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <yieldtrack/io/json_util.h>
#include <yieldtrack/study/sweep_figures.h>
#include <yieldtrack/study/sweep_outputs.h>

namespace yieldtrack::study {

namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// A value as CSV text: numbers and booleans as JSON, strings bare, null empty.
std::string cell(const Json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return csv_field(value.get<std::string>());
  return csv_field(value.dump());
}

// The metric's numeric values (booleans as 0/1) with their cases.
std::vector<std::pair<double, const CaseResult*>> numeric(const std::vector<CaseResult>& cases,
                                                          const std::string& metric) {
  std::vector<std::pair<double, const CaseResult*>> values;
  for (const CaseResult& c : cases) {
    const auto it = c.metrics.find(metric);
    if (it == c.metrics.end()) continue;
    if (it->is_number()) values.emplace_back(it->get<double>(), &c);
    if (it->is_boolean()) values.emplace_back(it->get<bool>() ? 1.0 : 0.0, &c);
  }
  return values;
}

double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (position - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// Smaller is worse for rates and margins, larger for errors and times.
bool smaller_is_worse(const std::string& metric) {
  return metric == "decay_rate" || metric == "certificate.rate" || metric == "plan.margin" ||
         metric == "converged" || metric == "certificate.valid" || metric == "plan.ok" ||
         metric == "fit.converged" || metric == "robust_certified" || metric == "robust_worst_rate";
}

Json parameters_of(const SweepSpec& spec, const CaseResult& c) {
  Json p = Json::object();
  for (std::size_t j = 0; j < spec.vary.size(); ++j) p[spec.vary[j].path] = c.values[j];
  return p;
}

Json metric_summary(const SweepSpec& spec, const std::vector<CaseResult>& cases,
                    const std::string& metric) {
  auto values = numeric(cases, metric);
  if (values.empty()) return {{"count", 0}};
  std::vector<double> sorted;
  double sum = 0;
  for (const auto& [v, c] : values) sorted.push_back(v), sum += v;
  std::sort(sorted.begin(), sorted.end());
  Json s = {{"count", sorted.size()},
            {"min", sorted.front()},
            {"q05", quantile(sorted, 0.05)},
            {"q25", quantile(sorted, 0.25)},
            {"median", quantile(sorted, 0.5)},
            {"q75", quantile(sorted, 0.75)},
            {"q95", quantile(sorted, 0.95)},
            {"max", sorted.back()},
            {"mean", sum / static_cast<double>(sorted.size())}};
  const bool smaller = smaller_is_worse(metric);
  std::stable_sort(values.begin(), values.end(), [&](const auto& a, const auto& b) {
    return smaller ? a.first < b.first : a.first > b.first;
  });
  Json worst = Json::array();
  for (std::size_t i = 0; i < std::min<std::size_t>(3, values.size()); ++i)
    worst.push_back({{"case", values[i].second->index},
                     {"value", values[i].first},
                     {"parameters", parameters_of(spec, *values[i].second)}});
  s["worst"] = worst;
  return s;
}

std::string number_text(const Json& value) {
  if (!value.is_number()) return value.dump();
  std::ostringstream out;
  out.precision(4);
  out << value.get<double>();
  return out.str();
}

// How many cases have a VALID certificate, of all cases (certified studies).
long certified_cases(const std::vector<CaseResult>& cases) {
  long n = 0;
  for (const CaseResult& c : cases) {
    const auto it = c.metrics.find("certificate.valid");
    n += it != c.metrics.end() && it->is_boolean() && it->get<bool>();
  }
  return n;
}

}  // namespace

long certified_over_box(const std::vector<CaseResult>& cases) {
  long n = 0;
  for (const CaseResult& c : cases) {
    const auto certified = c.metrics.find("robust_certified");
    const auto plants = c.metrics.find("robust_plants");
    n += certified != c.metrics.end() && plants != c.metrics.end() && certified->is_number() &&
         *certified == *plants;
  }
  return n;
}

std::string cases_csv(const SweepSpec& spec, const std::vector<CaseResult>& cases) {
  const std::vector<std::string> metrics = metric_names(spec);
  std::string csv = "case";
  const auto column = [&csv](const std::string& text) {
    csv += ',';
    csv += text;
  };
  for (const Parameter& p : spec.vary) column(csv_field(p.path));
  column("status");
  column("message");
  for (const std::string& m : metrics) column(m);
  csv += '\n';
  for (const CaseResult& c : cases) {
    csv += std::to_string(c.index);
    for (const Json& v : c.values) column(cell(v));
    column(c.status);
    column(csv_field(c.message));
    for (const std::string& m : metrics) column(cell(c.metrics.value(m, Json())));
    csv += '\n';
  }
  return csv;
}

Json sweep_summary_json(const SweepSpec& spec, const std::vector<CaseResult>& cases) {
  Json by_status = Json::object();
  for (const CaseResult& c : cases) by_status[c.status] = by_status.value(c.status, 0) + 1;

  Json parameters = Json::array();
  for (const Parameter& p : spec.vary) parameters.push_back(p.path);
  Json metrics = Json::object();
  for (const std::string& m : metric_names(spec)) metrics[m] = metric_summary(spec, cases, m);
  Json summary = {{"cases", cases.size()},
                  {"design", design_name(spec.design)},
                  {"parameters", parameters},
                  {"by_status", by_status},
                  {"metrics", metrics}};
  if (spec.certify && !spec.fit) summary["certified"] = certified_cases(cases);
  if (spec.box) summary["certified_over_box"] = certified_over_box(cases);
  return summary;
}

std::string sweep_summary_markdown(const SweepSpec& spec, const std::vector<CaseResult>& cases,
                                   const std::vector<std::string>& figures) {
  const Json summary = sweep_summary_json(spec, cases);
  std::ostringstream md;
  md << "# Sweep summary\n\n"
     << cases.size() << " cases, design " << design_name(spec.design) << ", parameters:";
  for (const Parameter& p : spec.vary) md << " `" << p.path << "`";
  md << ".";
  if (summary.contains("certified"))
    md << " Certified (certificate VALID) in " << summary["certified"].get<long>() << " of "
       << cases.size() << " cases.";
  if (summary.contains("certified_over_box"))
    md << " Certified on every sampled plant of the box in "
       << summary["certified_over_box"].get<long>() << " of " << cases.size()
       << " cases (a case: a VALID certificate on every plant of the box's sample; a sample, "
          "not proven for the box).";
  md << "\n\n| status | cases |\n|---|---|\n";
  for (const auto& [status, count] : summary["by_status"].items())
    md << "| " << status << " | " << count.get<long>() << " |\n";
  md << "\n| metric | count | min | 5 % | median | 95 % | max | worst case |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, s] : summary["metrics"].items()) {
    if (s["count"].get<long>() == 0) {
      md << "| " << name << " | 0 | | | | | | |\n";
      continue;
    }
    md << "| " << name << " | " << s["count"].get<long>() << " | " << number_text(s["min"]) << " | "
       << number_text(s["q05"]) << " | " << number_text(s["median"]) << " | "
       << number_text(s["q95"]) << " | " << number_text(s["max"]) << " | "
       << s["worst"][0]["case"].get<long>() << " |\n";
  }
  if (!figures.empty()) {
    md << "\n## Figures\n\n";
    for (const std::string& f : figures) md << "![" << f << "](" << f << ")\n\n";
  }
  return md.str();
}

std::vector<std::string> write_sweep_outputs(const SweepSpec& spec,
                                             const std::vector<CaseResult>& cases,
                                             const std::filesystem::path& dir, bool figures) {
  io::write_file_atomically(dir / "cases.csv", cases_csv(spec, cases));
  io::write_json_atomically(dir / "summary.json", sweep_summary_json(spec, cases));
  std::vector<std::string> files{"cases.csv", "summary.json"};
  const std::vector<std::string> svgs =
      figures ? write_sweep_figures(spec, cases, dir) : std::vector<std::string>{};
  io::write_file_atomically(dir / "summary.md", sweep_summary_markdown(spec, cases, svgs));
  files.push_back("summary.md");
  files.insert(files.end(), svgs.begin(), svgs.end());
  return files;
}

}  // namespace yieldtrack::study
