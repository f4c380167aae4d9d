#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/report/tracking_figures.h>
#include <yieldtrack/tracker/certificate.h>
#include <yieldtrack/tracker/closed_loop.h>

namespace yieldtrack::report {
namespace {

constexpr double kErrorFloor = 1e-12;  // below this, |ln(y/y_ref)| is rounding noise
const Color kReferenceColor{0, 0, 0};
const Color kBoundColor{214, 39, 40};
const Color kBoxBandColor{148, 103, 189};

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

void check_band(const OutputBand& band) {
  if (band.t.size() < 2)
    throw InputError("tracking.band.t", std::to_string(band.t.size()), "needs >= 2 times");
  require_same_length(band.t, band.y_min, "tracking.band.y_min");
  require_same_length(band.t, band.y_max, "tracking.band.y_max");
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

// A number for a legend: 4 significant digits ("D* = 0.2029").
std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

const Color kLimitColor{90, 90, 90};
const Color kRateColor{44, 160, 44};

std::vector<HLine> dilution_lines(const DilutionLimits& limits) {
  return {HLine{"D_min = " + short_number(limits.min), limits.min, kLimitColor, LineStyle::kDashed,
                1.5},
          HLine{"D_max = " + short_number(limits.max), limits.max, kLimitColor, LineStyle::kDotted,
                1.5}};
}

Panel output_panel(const std::vector<TrackingRun>& runs, const TrackingFigureOptions& o) {
  Panel panel =
      make_panel("(a) Output tracking", time_label(o.units), biomass_label("y", o.units), false);
  if (o.y_band) {  // first, so that the runs are drawn over it
    const OutputBand& band = *o.y_band;
    panel.series.push_back(
        make_series("y over the box (" + std::to_string(band.plants) + " plants)", band.t,
                    band.y_min, kBoxBandColor, LineStyle::kSolid, 1.0));
    panel.series.push_back(
        make_series("", band.t, band.y_max, kBoxBandColor, LineStyle::kSolid, 1.0));
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    panel.series.push_back(
        make_series("y, " + runs[i].plant, runs[i].t, runs[i].y, plant_color(i), plant_style(i)));
  }
  panel.series.push_back(make_series("y_ref", runs.front().t, runs.front().y_ref, kReferenceColor,
                                     LineStyle::kDashed, 1.5));
  if (o.production.y_min)
    panel.hlines.push_back(HLine{"y_min = " + short_number(*o.production.y_min),
                                 *o.production.y_min, kLimitColor, LineStyle::kDashed, 1.5});
  if (o.production.y_max)
    panel.hlines.push_back(HLine{"y_max = " + short_number(*o.production.y_max),
                                 *o.production.y_max, kLimitColor, LineStyle::kDotted, 1.5});
  return panel;
}

// D_ref = D* - y_ref'/y_ref = D* + D_FF along the first run's times.
std::vector<double> reference_dilution(const TrackingRun& run, double equilibrium) {
  std::vector<double> d(run.feedforward.size());
  std::transform(run.feedforward.begin(), run.feedforward.end(), d.begin(),
                 [equilibrium](double ff) { return equilibrium + ff; });
  return d;
}

Panel dilution_panel(const std::vector<TrackingRun>& runs, const TrackingFigureOptions& o) {
  Panel panel =
      make_panel("(b) Dilution rate (input)", time_label(o.units), rate_label("D", o.units), false);
  panel.hlines = dilution_lines(o.limits);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    panel.series.push_back(make_series("D, " + runs[i].plant, runs[i].t, runs[i].dilution,
                                       plant_color(i), plant_style(i)));
  }
  if (o.equilibrium_dilution && !runs.front().feedforward.empty()) {
    panel.series.push_back(make_series(
        "D_ref = D* - y_ref'/y_ref (D* = " + short_number(*o.equilibrium_dilution) + ")",
        runs.front().t, reference_dilution(runs.front(), *o.equilibrium_dilution), kReferenceColor,
        LineStyle::kDashed, 1.5));
  }
  return panel;
}

// The theorem's bound kappa e^{-L t/4} when it comes within two decades of the
// data by the end of the run; otherwise a note with kappa and L/4 (no line).
void add_bound(Panel& panel, const std::vector<TrackingRun>& runs, const DecayBound& bound) {
  const std::vector<double>& t = runs.front().t;
  double largest = 0.0;
  for (const TrackingRun& run : runs)
    for (double e : run.log_error) largest = std::max(largest, std::abs(e));
  const double log10_at_end =
      bound.log10_kappa - bound.decay_rate * (t.back() - t.front()) / std::log(10.0);
  const std::string rate_text = "L/4 = " + short_number(bound.decay_rate);
  const bool on_scale =
      bound.log10_kappa < 300.0 && largest > 0.0 && log10_at_end <= std::log10(largest) + 2.0;
  if (on_scale) {
    Series curve{"certified bound kappa e^{-Lt/4} (Theorem 1), " + rate_text,
                 t,
                 std::vector<double>(t.size()),
                 kBoundColor,
                 LineStyle::kDotted,
                 2.5};
    for (std::size_t k = 0; k < t.size(); ++k) {
      curve.y[k] = std::pow(
          10.0, bound.log10_kappa - bound.decay_rate * (t[k] - t.front()) / std::log(10.0));
    }
    panel.series.push_back(curve);
  } else {
    panel.notes.push_back(
        "certified bound kappa e^{-Lt/4}: kappa(z0=" + short_number(bound.deviation) + ") = 1e" +
        fixed(bound.log10_kappa, 1) + ", " + rate_text + " (above the panel)");
  }
  panel.notes.push_back("L = " + short_number(bound.rate) + ", limited by " + bound.binding);
}

// C e^{-r t} on the fit window, C the smallest with the observed |e| below it there.
void add_sharp_rate(Panel& panel, const TrackingRun& run, const SharpRateLine& sharp) {
  double log_c = -INFINITY;
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    if (run.t[k] < sharp.from || run.t[k] > sharp.to || run.log_error[k] == 0.0) continue;
    log_c = std::max(log_c, std::log(std::abs(run.log_error[k])) + sharp.rate * run.t[k]);
  }
  if (!std::isfinite(log_c)) return;
  Series line{"sharp rate r = " + short_number(sharp.rate) + " (" + sharp.limited_by + ")",
              {},
              {},
              kRateColor,
              LineStyle::kDashed,
              2.0};
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    if (run.t[k] < sharp.from || run.t[k] > sharp.to) continue;
    line.x.push_back(run.t[k]);
    line.y.push_back(std::max(std::exp(log_c - sharp.rate * run.t[k]), kErrorFloor));
  }
  if (line.x.size() >= 2) panel.series.push_back(line);
}

Panel error_panel(const std::vector<TrackingRun>& runs, const TrackingFigureOptions& o) {
  Panel panel = make_panel("(c) Tracking error", time_label(o.units), "|ln(y/y_ref)|", true);
  panel.log_floor = kErrorFloor;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    panel.series.push_back(make_series("observed |ln(y/y_ref)|, " + runs[i].plant, runs[i].t,
                                       absolute(runs[i].log_error), plant_color(i), plant_style(i),
                                       1.5));
  }
  if (o.sharp_rate) add_sharp_rate(panel, runs.front(), *o.sharp_rate);
  if (o.bound) {
    add_bound(panel, runs, *o.bound);
  } else {
    panel.notes.push_back("no valid certificate: bound omitted");
  }
  return panel;
}

std::vector<double> sampled(const AgeFunction& f, const std::vector<double>& t) {
  std::vector<double> out(t.size());
  std::transform(t.begin(), t.end(), out.begin(), [&f](double time) { return f(time); });
  return out;
}

std::vector<double> product(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(a.size());
  std::transform(a.begin(), a.end(), b.begin(), out.begin(), std::multiplies<>());
  return out;
}

// (d) D y achieved and planned with the demand; (e) the price.
void add_production_panels(std::vector<Panel>& panels, const std::vector<TrackingRun>& runs,
                           const TrackingFigureOptions& o) {
  const ProductionOptions& p = o.production;
  if (!p.weight && !p.demand) return;
  const std::vector<double>& t = runs.front().t;
  Panel harvest = make_panel("(d) Harvest rate", time_label(o.units),
                             with_unit("D y", flow_unit(o.units)), false);
  for (std::size_t i = 0; i < runs.size(); ++i)
    harvest.series.push_back(make_series("achieved D y, " + runs[i].plant, runs[i].t,
                                         product(runs[i].dilution, runs[i].y), plant_color(i),
                                         plant_style(i)));
  if (o.equilibrium_dilution && !runs.front().feedforward.empty())
    harvest.series.push_back(make_series(
        "planned D_ref y_ref", t,
        product(reference_dilution(runs.front(), *o.equilibrium_dilution), runs.front().y_ref),
        kReferenceColor, LineStyle::kDashed, 1.5));
  if (p.demand)
    harvest.series.push_back(make_series("demand d(t)", t, sampled(*p.demand, t),
                                         Color{255, 127, 14}, LineStyle::kDotted, 2.0));
  panels.push_back(harvest);
  if (!p.weight) return;
  Panel price = make_panel("(e) Price of the harvest", time_label(o.units), "w(t)", false);
  price.series.push_back(make_series("price w(t)", t, sampled(*p.weight, t), Color{148, 103, 189}));
  panels.push_back(price);
}

}  // namespace

Figure tracking_figure(const std::vector<TrackingRun>& runs, const TrackingFigureOptions& options) {
  if (runs.empty()) throw InputError("tracking", "[]", "needs at least one closed-loop run");
  for (const TrackingRun& run : runs) check_run(run);
  if (options.y_band) check_band(*options.y_band);
  Figure figure;
  figure.panels = {output_panel(runs, options), dilution_panel(runs, options),
                   error_panel(runs, options)};
  add_production_panels(figure.panels, runs, options);
  return figure;
}

Figure tracking_figure(const std::vector<TrackingRun>& runs, const DilutionLimits& limits,
                       const std::optional<DecayBound>& bound) {
  TrackingFigureOptions options;
  options.limits = limits;
  options.bound = bound;
  return tracking_figure(runs, options);
}

Figure reference_figure(const ReferencePlot& reference) {
  if (reference.t.size() < 2) {
    throw InputError("reference.t", std::to_string(reference.t.size()), "needs >= 2 times");
  }
  require_same_length(reference.t, reference.y_ref, "reference.y_ref");
  require_same_length(reference.t, reference.log_derivative, "reference.log_derivative");
  const ModelUnits& u = reference.units;
  Panel yield =
      make_panel("(a) Planned yield reference", time_label(u), biomass_label("y_ref", u), false);
  if (reference.y_min || reference.y_max) {
    const double low = reference.y_min.value_or(0.0);
    const double high =
        reference.y_max.value_or(*std::max_element(reference.y_ref.begin(), reference.y_ref.end()));
    yield.bands.push_back(Band{"capacity [y_min, y_max]", low, high, Color{198, 219, 239}});
  }
  yield.series.push_back(make_series("y_ref", reference.t, reference.y_ref, palette_color(0)));

  Panel dilution =
      make_panel("(b) Dilution along the reference", time_label(u), rate_label("D_ref", u), false);
  const double low = reference.limits.min + reference.margin;
  const double high = reference.limits.max - reference.margin;
  if (low <= high) {
    dilution.bands.push_back(Band{"D_min+m <= D <= D_max-m, m = " + short_number(reference.margin),
                                  low, high, Color{199, 233, 192}});
  }
  dilution.hlines = dilution_lines(reference.limits);
  dilution.hlines.push_back(HLine{"D* = " + short_number(reference.equilibrium_dilution),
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
  Panel panel = make_panel("Galerkin residual (section 6)", time_label(residual.units),
                           "r(t) = ||R[t]||_2", true);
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
