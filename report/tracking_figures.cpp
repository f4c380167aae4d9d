#include <algorithm>
#include <cmath>
#include <cstdio>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/report/tracking_figures.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/closed_loop.h>

namespace yieldtrack::report {
namespace {

constexpr double kErrorFloor = 1e-12;  // below this, |ln(y/y_ref)| is rounding noise
const Color kReferenceColor{0, 0, 0};
const Color kBoundColor{214, 39, 40};

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

void require_same_length(const std::vector<double>& t, const std::vector<double>& v,
                         const std::string& what) {
  if (v.size() != t.size()) {
    throw InputError(what, std::to_string(v.size()) + " values",
                     "needs one value per time (" + std::to_string(t.size()) + ")");
  }
}

void check_run(const TrackingRun& run) {
  const std::string base = "tracking." + run.plant;
  if (run.t.size() < 2)
    throw InputError(base + ".t", std::to_string(run.t.size()), "needs >= 2 times");
  require_same_length(run.t, run.y, base + ".y");
  require_same_length(run.t, run.y_ref, base + ".y_ref");
  require_same_length(run.t, run.dilution, base + ".dilution");
  require_same_length(run.t, run.log_error, base + ".log_error");
  if (!run.feedforward.empty()) require_same_length(run.t, run.feedforward, base + ".feedforward");
}

Panel make_panel(std::string title, std::string x_label, std::string y_label, bool log_y) {
  Panel panel;
  panel.title = std::move(title);
  panel.x_label = std::move(x_label);
  panel.y_label = std::move(y_label);
  panel.log_y = log_y;
  return panel;
}

Series make_series(std::string label, std::vector<double> x, std::vector<double> y, Color color,
                   LineStyle style = LineStyle::kSolid, double width = 2.0) {
  Series series;
  series.label = std::move(label);
  series.x = std::move(x);
  series.y = std::move(y);
  series.color = color;
  series.style = style;
  series.width = width;
  return series;
}

Color plant_color(std::size_t index) { return palette_color(static_cast<int>(index)); }
// Later plants dashed, so that curves lying on top of each other stay visible.
LineStyle plant_style(std::size_t index) {
  return index == 0 ? LineStyle::kSolid : LineStyle::kDashed;
}

std::vector<double> absolute(const std::vector<double>& v) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [](double x) { return std::abs(x); });
  return out;
}

std::vector<HLine> dilution_lines(const DilutionLimits& limits) {
  return {HLine{"D_min = " + format_number(limits.min), limits.min, Color{90, 90, 90},
                LineStyle::kDashed, 1.5},
          HLine{"D_max = " + format_number(limits.max), limits.max, Color{90, 90, 90},
                LineStyle::kDotted, 1.5}};
}

Panel output_panel(const std::vector<TrackingRun>& runs) {
  Panel panel = make_panel("(a) Output tracking", "t", "y(t)", false);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    panel.series.push_back(
        make_series("y, " + runs[i].plant, runs[i].t, runs[i].y, plant_color(i), plant_style(i)));
  }
  panel.series.push_back(make_series("y_ref", runs.front().t, runs.front().y_ref, kReferenceColor,
                                     LineStyle::kDashed, 1.5));
  return panel;
}

Panel dilution_panel(const std::vector<TrackingRun>& runs, const DilutionLimits& limits) {
  Panel panel = make_panel("(b) Dilution rate (input)", "t", "D(t) [1/time]", false);
  panel.hlines = dilution_lines(limits);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    panel.series.push_back(make_series("D, " + runs[i].plant, runs[i].t, runs[i].dilution,
                                       plant_color(i), plant_style(i)));
  }
  if (!runs.front().feedforward.empty()) {
    panel.series.push_back(make_series("D_FF = -y_ref'/y_ref", runs.front().t,
                                       runs.front().feedforward, kReferenceColor,
                                       LineStyle::kDotted, 1.5));
  }
  return panel;
}

// The certified bound kappa e^{-L t/4}, or its slope through the initial error.
void add_bound(Panel& panel, const std::vector<TrackingRun>& runs, const DecayBound& bound) {
  const std::vector<double>& t = runs.front().t;
  double initial = 0.0, largest = 0.0;
  for (const TrackingRun& run : runs) {
    initial = std::max(initial, std::abs(run.log_error.front()));
    for (double e : run.log_error) largest = std::max(largest, std::abs(e));
  }
  const double t_end = t.back();
  const double log10_at_end =
      bound.log10_kappa - bound.decay_rate * (t_end - t.front()) / std::log(10.0);
  const std::string rate_text = "L/4 = " + fixed(bound.decay_rate, 4);
  Series curve{"", t, std::vector<double>(t.size()), kBoundColor, LineStyle::kDashed, 2.0};
  const bool full =
      bound.log10_kappa < 300.0 && largest > 0.0 && log10_at_end <= std::log10(largest) + 2.0;
  const double anchor_log10 =
      full ? bound.log10_kappa
           : std::log10(std::max(initial > 0.0 ? initial : largest, kErrorFloor));
  for (std::size_t k = 0; k < t.size(); ++k) {
    curve.y[k] =
        std::pow(10.0, anchor_log10 - bound.decay_rate * (t[k] - t.front()) / std::log(10.0));
  }
  if (full) {
    curve.label = "bound kappa e^{-Lt/4}, " + rate_text;
  } else {
    curve.label = "certified slope, " + rate_text;
    panel.notes.push_back("kappa(z0=" + format_number(bound.deviation) + ") = 1e" +
                          fixed(bound.log10_kappa, 1) + " (bound off scale)");
  }
  panel.notes.push_back("L = " + fixed(bound.rate, 4) + ", limited by " + bound.binding);
  panel.series.push_back(curve);
}

Panel error_panel(const std::vector<TrackingRun>& runs, const std::optional<DecayBound>& bound) {
  Panel panel = make_panel("(c) Tracking error", "t", "|ln(y/y_ref)|", true);
  panel.log_floor = kErrorFloor;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    panel.series.push_back(make_series("|ln(y/y_ref)|, " + runs[i].plant, runs[i].t,
                                       absolute(runs[i].log_error), plant_color(i),
                                       plant_style(i)));
  }
  if (bound) {
    add_bound(panel, runs, *bound);
  } else {
    panel.notes.push_back("no certificate: bound omitted");
  }
  return panel;
}

}  // namespace

Figure tracking_figure(const std::vector<TrackingRun>& runs, const DilutionLimits& limits,
                       const std::optional<DecayBound>& bound) {
  if (runs.empty()) throw InputError("tracking", "[]", "needs at least one closed-loop run");
  for (const TrackingRun& run : runs) check_run(run);
  Figure figure;
  figure.panels = {output_panel(runs), dilution_panel(runs, limits), error_panel(runs, bound)};
  return figure;
}

Figure reference_figure(const ReferencePlot& reference) {
  if (reference.t.size() < 2) {
    throw InputError("reference.t", std::to_string(reference.t.size()), "needs >= 2 times");
  }
  require_same_length(reference.t, reference.y_ref, "reference.y_ref");
  require_same_length(reference.t, reference.log_derivative, "reference.log_derivative");
  Panel yield = make_panel("(a) Planned yield reference", "t", "y_ref(t)", false);
  if (reference.y_min || reference.y_max) {
    const double low = reference.y_min.value_or(0.0);
    const double high =
        reference.y_max.value_or(*std::max_element(reference.y_ref.begin(), reference.y_ref.end()));
    yield.bands.push_back(Band{"capacity [y_min, y_max]", low, high, Color{198, 219, 239}});
  }
  yield.series.push_back(make_series("y_ref", reference.t, reference.y_ref, palette_color(0)));

  Panel dilution = make_panel("(b) Dilution along the reference", "t", "D_ref(t) [1/time]", false);
  const double low = reference.limits.min + reference.margin;
  const double high = reference.limits.max - reference.margin;
  if (low <= high) {
    dilution.bands.push_back(Band{"D_min+m <= D <= D_max-m, m = " + format_number(reference.margin),
                                  low, high, Color{199, 233, 192}});
  }
  dilution.hlines = dilution_lines(reference.limits);
  dilution.hlines.push_back(HLine{"D* = " + format_number(reference.equilibrium_dilution),
                                  reference.equilibrium_dilution, Color{0, 0, 0}, LineStyle::kSolid,
                                  0.8});
  std::vector<double> d_ref(reference.t.size());
  std::transform(reference.log_derivative.begin(), reference.log_derivative.end(), d_ref.begin(),
                 [&](double v) { return reference.equilibrium_dilution - v; });
  dilution.series.push_back(
      make_series("D_ref = D* - y_ref'/y_ref", reference.t, d_ref, palette_color(1)));
  Figure figure;
  figure.panels = {yield, dilution};
  return figure;
}

Figure residual_figure(const ResidualRun& residual) {
  if (residual.t.size() < 2) {
    throw InputError("residual.t", std::to_string(residual.t.size()), "needs >= 2 times");
  }
  require_same_length(residual.t, residual.residual, "residual.residual");
  Panel panel = make_panel("Galerkin residual (section 6)", "t", "r(t) = ||R[t]||_2", true);
  panel.series.push_back(
      make_series("r(t), " + residual.plant, residual.t, residual.residual, palette_color(0)));
  if (!residual.relative.empty()) {
    require_same_length(residual.t, residual.relative, "residual.relative");
    panel.series.push_back(make_series("r(t) / ||x~[t]||_2", residual.t, residual.relative,
                                       palette_color(1), LineStyle::kDashed));
  }
  panel.log_floor = 1e-15;  // below: rounding noise of the residual quadrature
  Figure figure;
  figure.panels = {panel};
  figure.panel_height = 520;  // room for the many decades of a log axis
  return figure;
}

TrackingRun tracking_run(const ClosedLoopResult& result) {
  return TrackingRun{result.plant,    result.t,           result.y,        result.y_ref,
                     result.dilution, result.feedforward, result.log_error};
}

DecayBound decay_bound(const Certificate& certificate) {
  return DecayBound{certificate.rate, certificate.state_decay_rate, certificate.log10_overshoot,
                    certificate.overshoot_deviation, certificate.binding};
}

}  // namespace yieldtrack::report
