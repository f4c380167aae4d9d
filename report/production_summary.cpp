#include <cstdio>
#include <sstream>

#include <yieldtrack/report/summary.h>

namespace yieldtrack::report {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string optional_number(const std::optional<double>& v) { return v ? number(*v) : "-"; }

std::string intervals(const std::optional<std::vector<std::pair<double, double>>>& v) {
  if (!v) return "-";
  if (v->empty()) return "none";
  std::ostringstream out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    if (i == 3) {
      out << ", ... (" << v->size() << " in all)";
      break;
    }
    out << (i ? ", " : "") << "[" << number((*v)[i].first) << ", " << number((*v)[i].second) << "]";
  }
  return out.str();
}

void row(std::ostringstream& out, const std::string& plant, const std::string& what,
         const std::string& planned, const std::string& achieved) {
  out << "| " << what << " | " << plant << " | " << planned << " | " << achieved << " |\n";
}

nlohmann::json figures_json(const ProductionFigures& f) {
  auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  nlohmann::json violations = nullptr;
  if (f.capacity_violations) {
    violations = nlohmann::json::array();
    for (auto [a, b] : *f.capacity_violations) violations.push_back({a, b});
  }
  return {{"harvest", f.harvest},
          {"revenue", opt(f.revenue)},
          {"demand_misfit", opt(f.demand_misfit)},
          {"capacity_violations", violations}};
}

}  // namespace

std::string production_markdown(const std::vector<ProductionOutcome>& production,
                                const ModelUnits& units) {
  if (production.empty()) return "";
  std::ostringstream out;
  out << "## Production, planned vs achieved\n\n"
      << "Planned: the reference itself (D_ref y_ref, D_ref = D* - y_ref'/y_ref); achieved: the "
         "simulated plant (D y), over the simulated horizon.\n\n"
      << "| quantity | plant | planned | achieved |\n|---|---|---|---|\n";
  for (const ProductionOutcome& p : production) {
    row(out, p.plant, with_unit("harvest int D y dt", units.biomass), number(p.planned.harvest),
        number(p.achieved.harvest));
    if (p.achieved.revenue) {
      row(out, p.plant, "revenue int w D y dt", optional_number(p.planned.revenue),
          optional_number(p.achieved.revenue));
    }
    if (p.achieved.demand_misfit) {
      row(out, p.plant, "demand misfit int (D y - d)^2 dt",
          optional_number(p.planned.demand_misfit), optional_number(p.achieved.demand_misfit));
    }
    if (p.achieved.capacity_violations) {
      row(out, p.plant,
          "y outside [y_min, y_max]" + (units.time.empty() ? "" : ", t in " + units.time),
          intervals(p.planned.capacity_violations), intervals(p.achieved.capacity_violations));
    }
  }
  out << "\n";
  return out.str();
}

nlohmann::json production_summary_json(const std::vector<ProductionOutcome>& production) {
  nlohmann::json out = nlohmann::json::array();
  for (const ProductionOutcome& p : production) {
    out.push_back({{"plant", p.plant},
                   {"planned", figures_json(p.planned)},
                   {"achieved", figures_json(p.achieved)}});
  }
  return out;
}

}  // namespace yieldtrack::report
