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

TEST(TrackingFigure, HasThePanelsLabelsAndLegendOfIssue6) {
  testing::TempDir dir;
  const DecayBound bound{0.4, 0.1, 0.5, 0.1, "reference"};
  const Figure figure = tracking_figure(
      {synthetic_run("characteristics", 0.5), synthetic_run("galerkin", 0.6)}, {0.5, 1.5}, bound);
  ASSERT_EQ(figure.panels.size(), 3u);
  EXPECT_TRUE(figure.panels[2].log_y);
  const fs::path file = dir.path / "tracking.svg";
  write_svg(figure, file);
  const std::string svg = testing::read_text_file(file);
  ASSERT_TRUE(testing::svg_well_formed(svg));
  const auto texts = testing::svg_texts(svg);
  for (const char* piece :
       {"y(t)", "D(t) [1/time]", "|ln(y/y_ref)|", "y, characteristics", "y, galerkin", "y_ref",
        "D_min = 0.5", "D_max = 1.5", "D_FF", "L/4 = 0.1000", "limited by reference"}) {
    EXPECT_TRUE(contains_text(texts, piece)) << piece;
  }
  EXPECT_GT(testing::count_non_white(testing::render_png(file, dir.path / "t.png")), 10000);
}

TEST(TrackingFigure, DrawsTheFullBoundWhenKappaIsOnScale) {
  const DecayBound bound{0.4, 0.1, std::log10(2.0), 0.1, "observer"};
  const Figure figure = tracking_figure({synthetic_run("characteristics", 0.5)}, {0.5, 1.5}, bound);
  const Series& curve = series_labelled(figure.panels[2], "bound kappa");
  EXPECT_NEAR(curve.y.front(), 2.0, 1e-12);
  // kappa e^{-L t/4}: the ratio over one output step is e^{-0.1 dt}.
  for (std::size_t k = 1; k < curve.y.size(); ++k) {
    EXPECT_NEAR(curve.y[k] / curve.y[k - 1], std::exp(-0.1 * (curve.x[k] - curve.x[k - 1])), 1e-12);
  }
  // The bound holds for the synthetic error (0.5 e^{-t} <= 2 e^{-0.1 t}).
  const Series& error = figure.panels[2].series.front();
  for (std::size_t k = 0; k < error.y.size(); ++k) EXPECT_LE(error.y[k], curve.y[k]);
}

TEST(TrackingFigure, AnAstronomicalKappaGivesTheCertifiedSlopeAndSaysSo) {
  const DecayBound bound{0.4, 0.1, 57.3, 0.1, "internal"};
  const Figure figure = tracking_figure({synthetic_run("characteristics", 0.5)}, {0.5, 1.5}, bound);
  const Series& slope = series_labelled(figure.panels[2], "certified slope");
  EXPECT_NEAR(slope.y.front(), 0.5, 1e-12);  // through |e(0)|
  const auto& notes = figure.panels[2].notes;
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("1e57.3") != std::string::npos && n.find("bound off scale") != std::string::npos;
  }));
}

TEST(TrackingFigure, WithoutCertificateTheBoundIsOmittedAndTheLegendSaysSo) {
  const Figure figure =
      tracking_figure({synthetic_run("characteristics", 0.5)}, {0.5, 1.5}, std::nullopt);
  EXPECT_EQ(figure.panels[2].series.size(), 1u);
  ASSERT_EQ(figure.panels[2].notes.size(), 1u);
  EXPECT_EQ(figure.panels[2].notes[0], "no certificate: bound omitted");
}

TEST(TrackingFigure, RejectsMismatchedRuns) {
  TrackingRun run = synthetic_run("characteristics", 0.5);
  run.dilution.pop_back();
  EXPECT_THROW(tracking_figure({run}, {0.5, 1.5}, std::nullopt), InputError);
  EXPECT_THROW(tracking_figure({}, {0.5, 1.5}, std::nullopt), InputError);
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
  for (const char* piece : {"y_ref(t)", "D_ref(t) [1/time]", "capacity [y_min, y_max]",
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
