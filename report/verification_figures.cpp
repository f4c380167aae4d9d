#include <algorithm>
#include <cmath>

#include <yieldtrack/report/plot.h>
#include <yieldtrack/report/tracking_figures.h>
#include <yieldtrack/report/verification_figures.h>

namespace yieldtrack::report {
namespace {

namespace fs = std::filesystem;

TrackingFigureOptions figure_options(const VerificationResult& result, const Scenario& scenario,
                                     const Certificate* certificate,
                                     const RobustVerification* robust) {
  TrackingFigureOptions o;
  o.limits = {scenario.model.dilution_min, scenario.model.dilution_max};
  o.equilibrium_dilution = result.planning_dilution;
  if (certificate != nullptr && certificate->valid) o.bound = decay_bound(*certificate);
  o.sharp_rate = sharp_rate_line(result);
  o.production = scenario.simulation.production;
  o.units = scenario.model.units;
  if (robust != nullptr) o.y_band = output_band(*robust);
  return o;
}

// The runs drawn: both plants with --compare (the scenario's plant first), else the one run.
std::vector<TrackingRun> drawn_runs(const VerificationResult& result) {
  std::vector<TrackingRun> runs{tracking_run(result.run)};
  for (const ClosedLoopResult& other : result.compared_runs)
    if (other.plant != result.run.plant) runs.push_back(tracking_run(other));
  return runs;
}

}  // namespace

OutputBand output_band(const RobustVerification& robust) {
  return OutputBand{robust.t, robust.y_min, robust.y_max, robust.plants};
}

std::optional<SharpRateLine> sharp_rate_line(const VerificationResult& result) {
  if (!result.metrics.decay_rate || !std::isfinite(result.asymptotic_rate.value))
    return std::nullopt;
  return SharpRateLine{result.asymptotic_rate.value, result.metrics.decay_fit_start,
                       result.metrics.decay_fit_end, result.asymptotic_rate.limited_by};
}

std::vector<fs::path> write_verification_figures(const VerificationResult& result,
                                                 const Scenario& scenario,
                                                 const Certificate* certificate,
                                                 const fs::path& dir,
                                                 const RobustVerification* robust) {
  fs::create_directories(dir);
  std::vector<fs::path> files;
  files.push_back(dir / "tracking.svg");
  write_svg(
      tracking_figure(drawn_runs(result), figure_options(result, scenario, certificate, robust)),
      files.back());

  ReferencePlot plot;
  const int n = 800;
  const double horizon = result.run.t.back();
  for (int k = 0; k <= n; ++k) {
    const double t = horizon * k / n;
    plot.t.push_back(t);
    plot.y_ref.push_back(scenario.reference->value(t));
    plot.log_derivative.push_back(scenario.reference->log_derivative(t));
  }
  plot.equilibrium_dilution = result.planning_dilution;
  plot.limits = {scenario.model.dilution_min, scenario.model.dilution_max};
  plot.y_min = scenario.simulation.production.y_min;
  plot.y_max = scenario.simulation.production.y_max;
  plot.units = scenario.model.units;
  files.push_back(dir / "reference.svg");
  write_svg(reference_figure(plot), files.back());

  if (result.galerkin) {
    ResidualRun residual;
    residual.t = result.run.t;
    residual.residual = result.galerkin->residual;
    residual.relative = result.galerkin->residual_relative;
    residual.units = scenario.model.units;
    files.push_back(dir / "residual.svg");
    write_svg(residual_figure(residual), files.back());
  }
  return files;
}

}  // namespace yieldtrack::report
