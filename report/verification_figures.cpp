#include <algorithm>

#include <yieldtrack/report/plot.h>
#include <yieldtrack/report/tracking_figures.h>
#include <yieldtrack/report/verification_figures.h>

namespace yieldtrack::report {

namespace fs = std::filesystem;

std::vector<fs::path> write_verification_figures(const VerificationResult& result,
                                                 const Scenario& scenario,
                                                 const Certificate* certificate,
                                                 const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<fs::path> files;
  std::optional<DecayBound> bound;
  if (certificate != nullptr && certificate->valid) bound = decay_bound(*certificate);
  const DilutionLimits limits{scenario.model.dilution_min, scenario.model.dilution_max};
  files.push_back(dir / "tracking.svg");
  write_svg(tracking_figure({tracking_run(result.run)}, limits, bound), files.back());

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
  plot.limits = limits;
  files.push_back(dir / "reference.svg");
  write_svg(reference_figure(plot), files.back());

  if (result.galerkin) {
    ResidualRun residual;
    residual.t = result.run.t;
    residual.residual = result.galerkin->residual;
    residual.relative = result.galerkin->residual_relative;
    files.push_back(dir / "residual.svg");
    write_svg(residual_figure(residual), files.back());
  }
  return files;
}

}  // namespace yieldtrack::report
