// The figures of a fit (report/fit_figures.h).
#include <algorithm>
#include <cmath>

#include <yieldtrack/model/number_text.h>
#include <yieldtrack/model/units.h>
#include <yieldtrack/report/fit_figures.h>

namespace yieldtrack::report {
namespace {

namespace fs = std::filesystem;

const Color kDataColor{31, 119, 180}, kFitColor{0, 0, 0}, kBandColor{214, 39, 40};

Series line(std::string label, std::vector<double> x, std::vector<double> y, Color color,
            LineStyle style = LineStyle::kSolid, bool markers = false) {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = color;
  s.style = style;
  s.markers = markers;
  return s;
}

// The measured rows of a log (finite y) that entered the fit.
void measured(const ExperimentFit& x, const std::vector<double>& values, std::vector<double>& t,
              std::vector<double>& v) {
  for (std::size_t i = 0; i < x.t.size(); ++i)
    if (x.used[i] && std::isfinite(values[i])) {
      t.push_back(x.t[i]);
      v.push_back(values[i]);
    }
}

std::string residual_label(const FitResult& r) {
  return r.noise == NoiseModel::kRelative ? std::string("ln y - ln y_fit")
                                          : biomass_label("y - y_fit", r.fitted_model.units);
}

}  // namespace

std::vector<std::string> fit_figure_names() { return {"fit.svg", "residuals.svg", "profiles.svg"}; }

Figure fit_data_figure(const FitResult& r) {
  Figure figure;
  const ModelUnits& units = r.fitted_model.units;
  for (const ExperimentFit& x : r.experiments) {
    Panel panel;
    panel.title = x.source + ": data and fit (residual sd " + significant(r.residual_sd, 3) + ")";
    panel.x_label = time_label(units);
    panel.y_label = biomass_label("y", units);
    std::vector<double> t, y;
    measured(x, x.y, t, y);
    panel.series.push_back(line("measured y", t, y, kDataColor, LineStyle::kSolid, true));
    panel.series.push_back(line("fitted y", x.curve_t, x.curve_y, kFitColor));
    panel.series.push_back(
        line("95 % band of the fit", x.curve_t, x.curve_low, kBandColor, LineStyle::kDashed));
    panel.series.push_back(line("", x.curve_t, x.curve_high, kBandColor, LineStyle::kDashed));
    figure.panels.push_back(panel);
  }
  return figure;
}

Figure fit_residual_figure(const FitResult& r) {
  Panel panel;
  panel.title = "residuals (" + noise_name(r.noise) + " noise)";
  panel.x_label = time_label(r.fitted_model.units);
  panel.y_label = residual_label(r);
  for (std::size_t e = 0; e < r.experiments.size(); ++e) {
    std::vector<double> t, v;
    measured(r.experiments[e], r.experiments[e].residuals, t, v);
    panel.series.push_back(line(r.experiments[e].source, t, v, palette_color(static_cast<int>(e)),
                                LineStyle::kSolid, true));
  }
  HLine zero;
  zero.y = 0;
  panel.hlines.push_back(zero);
  Figure figure;
  figure.panels.push_back(panel);
  return figure;
}

Figure fit_profile_figure(const FitResult& r) {
  Figure figure;
  const double threshold = r.t_quantile * r.t_quantile;
  for (const ParameterEstimate& e : r.estimates) {
    if (!e.profiled || e.profile.size() < 2) continue;
    Panel panel;
    panel.title =
        "profile likelihood of " + e.name + " (" + e.name + " = " + significant(e.value, 4) + ")";
    panel.x_label = e.name;
    panel.y_label = "Delta = (S - S_min) / s^2";
    std::vector<double> v, d;
    for (const ProfilePoint& p : e.profile) v.push_back(p.value), d.push_back(p.delta);
    panel.series.push_back(
        line("profile: the others refitted", v, d, kDataColor, LineStyle::kSolid, true));
    if (std::isfinite(e.standard_error) && e.standard_error > 0) {
      std::vector<double> x, q;  // the quadratic the interval_95 assumes
      for (int k = 0; k <= 100; ++k) {
        x.push_back(v.front() + (v.back() - v.front()) * k / 100);
        q.push_back(std::pow((x.back() - e.value) / e.standard_error, 2));
      }
      panel.series.push_back(
          line("((v - estimate) / SE)^2, the interval_95's", x, q, kFitColor, LineStyle::kDotted));
    }
    HLine level;
    level.label = "95 % threshold t^2 = " + significant(threshold, 4);
    level.y = threshold;
    level.color = kBandColor;
    panel.hlines.push_back(level);
    if (!e.profile_low || !e.profile_high)
      panel.notes.push_back("below the threshold up to a bound: not identifiable from these data");
    figure.panels.push_back(panel);
  }
  return figure;
}

std::vector<fs::path> write_fit_figures(const FitResult& r, const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<fs::path> files;
  const auto write = [&](const Figure& figure, const char* name) {
    if (figure.panels.empty()) return;
    files.push_back(dir / name);
    write_svg(figure, files.back());
  };
  write(fit_data_figure(r), "fit.svg");
  write(fit_residual_figure(r), "residuals.svg");
  write(fit_profile_figure(r), "profiles.svg");
  return files;
}

}  // namespace yieldtrack::report
