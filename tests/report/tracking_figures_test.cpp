// The tracking, reference and residual figures: the panels, their labels and
// legend entries, the certified bound's values, D_ref = D* - v', rendering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "svg_inspect.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/report/tracking_figures.h>

namespace yieldtrack::report {
namespace {

namespace fs = std::filesystem;

// A synthetic run: y_ref = 3 - 2 e^{-t}, e(t) = 0.5 e^{-t} cos(3t), y = y_ref e^{e}.
TrackingRun synthetic_run(const std::string& plant, double scale) {
  TrackingRun run;
  run.plant = plant;
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.025 * i;
    const double y_ref = 3.0 - 2.0 * std::exp(-t);
    const double e = scale * std::exp(-t) * std::cos(3.0 * t);
    run.t.push_back(t);
    run.y_ref.push_back(y_ref);
    run.log_error.push_back(e);
    run.y.push_back(y_ref * std::exp(e));
    run.feedforward.push_back(-2.0 * std::exp(-t) / y_ref);
    run.dilution.push_back(std::clamp(1.0 + run.feedforward.back() + 2.0 * e, 0.5, 1.5));
  }
  return run;
}

bool contains_text(const std::vector<std::string>& texts, const std::string& piece) {
  return std::any_of(texts.begin(), texts.end(),
                     [&](const std::string& t) { return t.find(piece) != std::string::npos; });
}

const Series& series_labelled(const Panel& panel, const std::string& prefix) {
  for (const Series& s : panel.series) {
    if (s.label.rfind(prefix, 0) == 0) return s;
  }
  throw std::runtime_error("no series " + prefix);
}

TrackingFigureOptions paper_options() {
  TrackingFigureOptions o;
  o.limits = {0.5, 1.5};
  o.equilibrium_dilution = 0.20292823077327188;
  o.units = {"h", "g/L"};
  return o;
}

TEST(TrackingFigure, BothPlantsUnitsRoundedLegendsAndTheReferenceDilution) {
  testing::TempDir dir;
  TrackingFigureOptions o = paper_options();
  o.bound = DecayBound{0.4, 0.1, 0.5, 0.1, "reference"};
  const TrackingRun exact = synthetic_run("characteristics", 0.5);
  const Figure figure = tracking_figure({exact, synthetic_run("galerkin", 0.6)}, o);
  ASSERT_EQ(figure.panels.size(), 3u);
  EXPECT_TRUE(figure.panels[2].log_y);
  // (b): D of both plants and D_ref = D* - y_ref'/y_ref = D* + D_FF, not D_FF
  const Series& d_ref = series_labelled(figure.panels[1], "D_ref = D* - y_ref'/y_ref");
  for (std::size_t k = 0; k < exact.t.size(); ++k)
    EXPECT_NEAR(d_ref.y[k], 0.20292823077327188 + exact.feedforward[k], 1e-15);
  const fs::path file = dir.path / "tracking.svg";
  write_svg(figure, file);
  const std::string svg = testing::read_text_file(file);
  ASSERT_TRUE(testing::svg_well_formed(svg));
  const auto texts = testing::svg_texts(svg);
  for (const char* piece :
       {"t [h]", "y [g/L]", "D [1/h]", "|ln(y/y_ref)|", "y, characteristics", "y, galerkin",
        "D, galerkin", "observed |ln(y/y_ref)|, galerkin", "y_ref", "D_min = 0.5", "D_max = 1.5",
        "(D* = 0.2029)", "L/4 = 0.1", "limited by reference"}) {
    EXPECT_TRUE(contains_text(texts, piece)) << piece;
  }
  EXPECT_FALSE(contains_text(texts, "D_FF"));
  EXPECT_FALSE(contains_text(texts, "0.20292823"));  // rounded to 4 digits
}

TEST(TrackingFigure, DrawsTheTheoremsBoundWhenItComesOnScale) {
  TrackingFigureOptions o = paper_options();
  o.bound = DecayBound{0.4, 0.1, std::log10(2.0), 0.1, "observer"};
  const Figure figure = tracking_figure({synthetic_run("characteristics", 0.5)}, o);
  const Series& curve = series_labelled(figure.panels[2], "certified bound kappa");
  EXPECT_EQ(curve.style, LineStyle::kDotted);  // not styled like the data
  EXPECT_NEAR(curve.y.front(), 2.0, 1e-12);    // kappa, not |e(0)|
  // kappa e^{-L t/4}: the ratio over one output step is e^{-0.1 dt}.
  for (std::size_t k = 1; k < curve.y.size(); ++k) {
    EXPECT_NEAR(curve.y[k] / curve.y[k - 1], std::exp(-0.1 * (curve.x[k] - curve.x[k - 1])), 1e-12);
  }
  // The bound holds for the synthetic error (0.5 e^{-t} <= 2 e^{-0.1 t}).
  const Series& error = figure.panels[2].series.front();
  for (std::size_t k = 0; k < error.y.size(); ++k) EXPECT_LE(error.y[k], curve.y[k]);
}

TEST(TrackingFigure, AnAstronomicalKappaIsANoteNotALineThroughTheData) {
  TrackingFigureOptions o = paper_options();
  o.bound = DecayBound{0.4, 0.1, 2427.0, 0.1, "internal"};
  const Figure figure = tracking_figure({synthetic_run("characteristics", 0.5)}, o);
  for (const Series& s : figure.panels[2].series)
    EXPECT_EQ(s.label.find("certified"), std::string::npos);
  const auto& notes = figure.panels[2].notes;
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("1e2427.0") != std::string::npos &&
           n.find("above the panel") != std::string::npos;
  }));
}

TEST(TrackingFigure, SharpRateIsTheSmallestExponentialAboveTheObservedErrorOnTheFitWindow) {
  TrackingFigureOptions o = paper_options();
  o.sharp_rate = SharpRateLine{1.0, 1.0, 8.0, "controller"};
  const TrackingRun run = synthetic_run("characteristics", 0.5);  // |e| = 0.5 e^{-t} |cos 3t|
  const Figure figure = tracking_figure({run}, o);
  const Series& line = series_labelled(figure.panels[2], "sharp rate r = 1 (controller)");
  EXPECT_EQ(line.style, LineStyle::kDashed);
  EXPECT_GE(line.x.front(), 1.0);
  EXPECT_LE(line.x.back(), 8.0);
  double closest = INFINITY;
  for (std::size_t k = 0; k < line.x.size(); ++k) {
    const double e = 0.5 * std::exp(-line.x[k]) * std::abs(std::cos(3 * line.x[k]));
    EXPECT_GE(line.y[k], e * (1 - 1e-12));
    closest = std::min(closest, line.y[k] / e);
    // the envelope of 0.5 e^{-t} |cos 3t| at rate 1 is 0.5 e^{-t} (|cos| reaches 1 on the grid)
    EXPECT_NEAR(line.y[k], 0.5 * std::exp(-line.x[k]), 0.5 * std::exp(-line.x[k]) * 2e-3);
  }
  EXPECT_NEAR(closest, 1.0, 1e-12);  // it touches the data
}

TEST(TrackingFigure, WithoutCertificateTheBoundIsOmittedAndTheLegendSaysSo) {
  const Figure figure = tracking_figure({synthetic_run("characteristics", 0.5)}, paper_options());
  EXPECT_EQ(figure.panels[2].series.size(), 1u);
  ASSERT_EQ(figure.panels[2].notes.size(), 1u);
  EXPECT_EQ(figure.panels[2].notes[0], "no valid certificate: bound omitted");
}

TEST(TrackingFigure, DemandAndPricePlansGetProductionPanelsAndCapacityBounds) {
  TrackingFigureOptions o = paper_options();
  o.production.demand = AgeFunction::formula("1.2 + 0.1*t", {}, "d", "t");
  o.production.weight = AgeFunction::formula("1 + 0.8*sin(pi*t)", {}, "w", "t");
  o.production.y_min = 1.0;
  o.production.y_max = 3.0;
  const TrackingRun run = synthetic_run("characteristics", 0.5);
  const Figure figure = tracking_figure({run}, o);
  ASSERT_EQ(figure.panels.size(), 5u);
  const Panel& harvest = figure.panels[3];
  EXPECT_EQ(harvest.y_label, "D y [g/L/h]");
  const Series& achieved = series_labelled(harvest, "achieved D y");
  const Series& planned = series_labelled(harvest, "planned D_ref y_ref");
  const Series& demand = series_labelled(harvest, "demand d(t)");
  for (std::size_t k = 0; k < run.t.size(); k += 37) {
    EXPECT_DOUBLE_EQ(achieved.y[k], run.dilution[k] * run.y[k]);
    EXPECT_NEAR(planned.y[k], (0.20292823077327188 + run.feedforward[k]) * run.y_ref[k], 1e-15);
    EXPECT_NEAR(demand.y[k], 1.2 + 0.1 * run.t[k], 1e-12);
  }
  EXPECT_NEAR(series_labelled(figure.panels[4], "price w(t)").y[20],
              1 + 0.8 * std::sin(M_PI * run.t[20]), 1e-12);
  const auto& lines = figure.panels[0].hlines;
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].label, "y_min = 1");
  EXPECT_EQ(lines[1].y, 3.0);
}

TEST(TrackingFigure, SvgHoldsNoMorePointsThanTheEyeResolves) {
  // 100001 samples of a smooth curve: thinned to a quarter pixel, the SVG is
  // a few kB; a curve with 100001 jagged points keeps what is visible.
  TrackingRun run;
  run.plant = "characteristics";
  for (int i = 0; i <= 100000; ++i) {
    const double t = 1e-4 * i, y_ref = 2 + std::tanh(t - 5);
    run.t.push_back(t);
    run.y_ref.push_back(y_ref);
    run.y.push_back(y_ref);
    run.log_error.push_back(1e-3 * std::exp(-t));
    run.feedforward.push_back(0.0);
    run.dilution.push_back(1.0);
  }
  testing::TempDir dir;
  write_svg(tracking_figure({run}, paper_options()), dir.path / "smooth.svg");
  EXPECT_LT(fs::file_size(dir.path / "smooth.svg"), 80000u);
}

TEST(TrackingFigure, RejectsMismatchedRuns) {
  TrackingRun run = synthetic_run("characteristics", 0.5);
  run.dilution.pop_back();
  EXPECT_THROW(tracking_figure({run}, paper_options()), InputError);
  EXPECT_THROW(tracking_figure({}, paper_options()), InputError);
}

// The band of y over a box's plants: panel (a) draws y_min(t) and y_max(t)
// as two thin lines under the runs, with one legend entry; it is drawn in
// the SVG (its colour's pixels appear only with it), and a band of another
// length is refused.
TEST(TrackingFigure, DrawsTheBandOfYOverTheBoxsPlants) {
  const TrackingRun low = synthetic_run("characteristics", 0.3);
  const TrackingRun high = synthetic_run("characteristics", 0.6);
  OutputBand band{low.t, {}, {}, 2};
  for (std::size_t k = 0; k < low.t.size(); ++k) {
    band.y_min.push_back(std::min(low.y[k], high.y[k]));
    band.y_max.push_back(std::max(low.y[k], high.y[k]));
  }
  TrackingFigureOptions o = paper_options();
  o.y_band = band;
  const Figure figure = tracking_figure({synthetic_run("characteristics", 0.45)}, o);
  const Panel& output = figure.panels[0];
  ASSERT_EQ(output.series.size(), 4u);  // the band's two lines, y and y_ref
  const Series& lower = series_labelled(output, "y over the box (2 plants)");
  EXPECT_EQ(lower.y, band.y_min);
  EXPECT_TRUE(output.series[1].label.empty());  // one legend entry for the band
  EXPECT_EQ(output.series[1].y, band.y_max);
  EXPECT_LT(lower.width, series_labelled(output, "y, characteristics").width);
  testing::TempDir dir;
  write_svg(figure, dir.path / "band.svg");
  const auto texts = testing::svg_texts(testing::read_text_file(dir.path / "band.svg"));
  EXPECT_TRUE(contains_text(texts, "y over the box (2 plants)"));
  TrackingFigureOptions plain = paper_options();
  write_svg(tracking_figure({synthetic_run("characteristics", 0.45)}, plain),
            dir.path / "plain.svg");
  const auto band_pixels = [&](const char* name) {
    return testing::count_near(testing::render_png(dir.path / (std::string(name) + ".svg"),
                                                   dir.path / (std::string(name) + ".png")),
                               148, 103, 189, 30);
  };
  EXPECT_GT(band_pixels("band"), 100 + band_pixels("plain"));
  o.y_band->y_max.pop_back();
  EXPECT_THROW(tracking_figure({low}, o), InputError);
}

TEST(ReferenceFigure, DilutionIsDStarMinusLogDerivativeInsideTheMarginBand) {
  ReferencePlot plot;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.05 * i;
    plot.t.push_back(t);
    plot.y_ref.push_back(std::exp(0.2 * std::sin(t)));
    plot.log_derivative.push_back(0.2 * std::cos(t));
  }
  plot.equilibrium_dilution = 1.0;
  plot.limits = {0.5, 1.5};
  plot.margin = 0.05;
  plot.y_min = 0.7;
  plot.y_max = 1.4;
  plot.units = {"h", "g/L"};
  const Figure figure = reference_figure(plot);
  ASSERT_EQ(figure.panels.size(), 2u);
  const Band& capacity = figure.panels[0].bands.at(0);
  EXPECT_DOUBLE_EQ(capacity.low, 0.7);
  EXPECT_DOUBLE_EQ(capacity.high, 1.4);
  const Band& allowed = figure.panels[1].bands.at(0);
  EXPECT_DOUBLE_EQ(allowed.low, 0.55);
  EXPECT_DOUBLE_EQ(allowed.high, 1.45);
  const Series& d_ref = figure.panels[1].series.at(0);
  for (std::size_t k = 0; k < plot.t.size(); ++k) {
    EXPECT_NEAR(d_ref.y[k], 1.0 - 0.2 * std::cos(plot.t[k]), 1e-15);
  }
  testing::TempDir dir;
  write_svg(figure, dir.path / "reference.svg");
  const auto texts = testing::svg_texts(testing::read_text_file(dir.path / "reference.svg"));
  for (const char* piece : {"y_ref [g/L]", "D_ref [1/h]", "t [h]", "capacity [y_min, y_max]",
                            "D_ref = D* - y_ref'/y_ref", "m = 0.05", "D* = 1"}) {
    EXPECT_TRUE(contains_text(texts, piece)) << piece;
  }
}

TEST(ResidualFigure, IsALogPlotOfTheResidual) {
  ResidualRun run;
  for (int i = 0; i <= 100; ++i) {
    run.t.push_back(0.1 * i);
    run.residual.push_back(0.05 * std::exp(-2.0 * 0.1 * i));
    run.relative.push_back(0.02 * std::exp(-2.0 * 0.1 * i));
  }
  const Figure figure = residual_figure(run);
  ASSERT_EQ(figure.panels.size(), 1u);
  EXPECT_TRUE(figure.panels[0].log_y);
  testing::TempDir dir;
  write_svg(figure, dir.path / "residual.svg");
  const auto texts = testing::svg_texts(testing::read_text_file(dir.path / "residual.svg"));
  EXPECT_TRUE(contains_text(texts, "r(t), galerkin"));
  EXPECT_TRUE(contains_text(texts, "r(t) = ||R[t]||_2"));
  EXPECT_GT(testing::count_non_white(
                testing::render_png(dir.path / "residual.svg", dir.path / "residual.png")),
            5000);
}

}  // namespace
}  // namespace yieldtrack::report
