// The pipeline's human summary (summary.md) and its machine twin (summary.json).
//
// summary.md states in a few lines what was planned, whether the reference is
// in the validity class Y (ValidYref) with which margin, the certified rate
// L(y_ref) of Theorem 1 (def_L(yref)) and which term limits it (observer beta1,
// internal dynamics sigma, or the reference margin mu1 (mu1(yref))), and how
// tracking went on each plant; it embeds the SVG figures with ![...](file.svg).
// Inputs are plain typed data so the text can be produced (and tested)
// without running the numerics.
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yieldtrack/model/units.h>
#include <yieldtrack/tracker/certificate.h>

namespace yieldtrack::report {

struct PlanOutcome {
  std::string kind;             // "transition" | "periodic"
  std::string objective;        // "min_time", "margin", "harvest", ...
  double horizon = 0.0;         // duration or period of the planned reference
  double from = 0.0, to = 0.0;  // transitions
  double objective_value = 0.0;
  std::optional<double> objective_steady_state;
  double margin = 0.0;                          // validity margin reached
  double sup_ratio = 0.0, inf_ratio = 0.0;      // sup and inf of y_ref'/y_ref
  double lower_limit = 0.0, upper_limit = 0.0;  // D* - D_max, D* - D_min
  bool in_class = false;
  std::string solver_status;
  int iterations = 0;
  double seconds = 0.0;
  std::string message;
  // A plan for an uncertainty box: "robust class Y proven for the box ..." ("" otherwise).
  std::string robust;
};

struct PlantOutcome {
  std::string plant;  // "characteristics", "galerkin"
  double horizon = 0.0;
  double final_abs_error = 0.0;  // |ln(y/y_ref)| at the horizon
  double max_abs_error = 0.0;
  std::optional<double> settling_time;   // to 1 %
  std::optional<double> observed_decay;  // fitted rate of |e|
  double saturation_fraction = 0.0;
  std::optional<double> mean_residual;  // Galerkin: time mean of r(t)
  std::vector<std::string> warnings;
};

// Production of one plant over the simulated horizon, as planned (the
// reference: int D_ref y_ref, D_ref = D* - y_ref'/y_ref) and as achieved.
struct ProductionFigures {
  double harvest = 0.0;
  std::optional<double> revenue, demand_misfit;
  std::optional<std::vector<std::pair<double, double>>> capacity_violations;
};
struct ProductionOutcome {
  std::string plant;
  ProductionFigures planned, achieved;
};

struct FigureLink {
  std::string caption;
  std::string file;  // relative to summary.md
};

struct SummaryInput {
  std::string title = "yieldtrack pipeline";
  std::string source;  // the pipeline file
  std::optional<PlanOutcome> plan;
  std::optional<Certificate> certificate;  // of Theorem 1 (tracker/certificate.h)
  std::vector<PlantOutcome> plants;
  std::vector<ProductionOutcome> production;  // planned vs achieved, per plant
  std::vector<FigureLink> figures;
  std::vector<std::string> files;  // other outputs written alongside
  std::vector<std::string> notes;
  ModelUnits units;  // of the planning model: table headers "settling (1 %) [h]"
};

std::string summary_markdown(const SummaryInput& input);
// The "Production, planned vs achieved" section (empty without production).
std::string production_markdown(const std::vector<ProductionOutcome>& production,
                                const ModelUnits& units = {});
nlohmann::json production_summary_json(const std::vector<ProductionOutcome>& production);
nlohmann::json summary_json(const SummaryInput& input);
// Writes summary.md and summary.json for `input` into `out_dir` (atomically).
void write_summary(const SummaryInput& input, const std::filesystem::path& out_dir);

}  // namespace yieldtrack::report
