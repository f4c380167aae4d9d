// The figure API: valid SVG with the labels and legend entries as text,
// a non-blank rendering in the requested colours, guarded inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "svg_inspect.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/report/plot.h>

namespace yieldtrack::report {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

bool has_text(const std::vector<std::string>& texts, const std::string& wanted) {
  return std::find(texts.begin(), texts.end(), wanted) != texts.end();
}

Series sine(const std::string& label, double phase, Color color) {
  Series s;
  s.label = label;
  s.color = color;
  for (int i = 0; i <= 200; ++i) {
    s.x.push_back(0.05 * i);
    s.y.push_back(2.0 + std::sin(0.05 * i + phase));
  }
  return s;
}

Figure two_panels() {
  Panel top;
  top.title = "Top panel";
  top.x_label = "t";
  top.y_label = "y(t)";
  top.series = {sine("first series", 0.0, Color{214, 39, 40}),
                sine("second #2", 1.0, Color{31, 119, 180})};
  top.bands = {Band{"capacity band", 1.5, 2.5, Color{198, 219, 239}}};
  Panel bottom;
  bottom.title = "Bottom panel";
  bottom.x_label = "time";
  bottom.y_label = "D(t) [1/time]";
  bottom.log_y = true;
  bottom.series = {sine("log series", 0.5, Color{44, 160, 44})};
  bottom.hlines = {HLine{"D_max", 2.8, std::nullopt, LineStyle::kDashed, 1.5}};
  bottom.notes = {"a note"};
  Figure figure;
  figure.panels = {top, bottom};
  return figure;
}

TEST(Plot, WritesWellFormedSvgWithLabelsAndLegend) {
  TempDir dir;
  const fs::path file = dir.path / "two.svg";
  const PlotSummary summary = write_svg(two_panels(), file);
  EXPECT_TRUE(summary.warnings.empty());
  const std::string svg = testing::read_text_file(file);
  EXPECT_TRUE(testing::svg_well_formed(svg));
  const auto texts = testing::svg_texts(svg);
  for (const char* wanted :
       {"Top panel", "Bottom panel", "t", "time", "y(t)", "D(t) [1/time]", "first series",
        "second #2", "capacity band", "log series", "D_max", "a note"}) {
    EXPECT_TRUE(has_text(texts, wanted)) << wanted;
  }
  // Only the final file is left: the temporary was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 1);
}

TEST(Plot, RendersNonBlankInTheSeriesColours) {
  TempDir dir;
  const fs::path file = dir.path / "two.svg";
  write_svg(two_panels(), file);
  const testing::Image image = testing::render_png(file, dir.path / "two.png");
  ASSERT_GT(image.width, 500);
  const long total = static_cast<long>(image.pixels.size());
  const long ink = testing::count_non_white(image);
  EXPECT_GT(ink, total / 100);  // lines, text and the band
  EXPECT_LT(ink, total / 2);    // the background is white, not black
  EXPECT_GT(testing::count_near(image, 214, 39, 40, 30), 200);    // red series
  EXPECT_GT(testing::count_near(image, 44, 160, 44, 30), 200);    // green series
  EXPECT_GT(testing::count_near(image, 198, 219, 239, 6), 5000);  // the band's fill
}

TEST(Plot, SameFigureGivesSameSvgWhateverWasDrawnBefore) {
  TempDir dir;
  Figure simple;
  Panel panel;
  panel.series = {sine("s", 0.0, Color{0, 0, 0})};
  simple.panels = {panel};
  write_svg(simple, dir.path / "a.svg");
  write_svg(two_panels(), dir.path / "b.svg");
  write_svg(simple, dir.path / "c.svg");
  EXPECT_EQ(testing::read_text_file(dir.path / "a.svg"),
            testing::read_text_file(dir.path / "c.svg"));
}

TEST(Plot, LogAxisClipsNonPositiveValuesAndSaysSo) {
  TempDir dir;
  Panel panel;
  panel.title = "log";
  panel.log_y = true;
  Series s;
  s.label = "decay";
  for (int i = 0; i < 50; ++i) {
    s.x.push_back(i);
    s.y.push_back(i < 3 ? 0.0 : std::exp(-0.2 * i));
  }
  panel.series = {s};
  Figure figure;
  figure.panels = {panel};
  const PlotSummary summary = write_svg(figure, dir.path / "log.svg");
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("3 values"), std::string::npos) << summary.warnings[0];
  const auto texts = testing::svg_texts(testing::read_text_file(dir.path / "log.svg"));
  EXPECT_TRUE(std::any_of(texts.begin(), texts.end(), [](const std::string& t) {
    return t.find("drawn at") != std::string::npos;
  }));
  // Nothing positive at all: an error, not an empty plot.
  for (double& y : figure.panels[0].series[0].y) y = -1.0;
  EXPECT_THROW(write_svg(figure, dir.path / "bad.svg"), InputError);
}

TEST(Plot, RejectsBadInputBeforePlplotSeesIt) {
  TempDir dir;
  Figure empty;
  EXPECT_THROW(write_svg(empty, dir.path / "x.svg"), InputError);
  Figure figure = two_panels();
  figure.panels[0].series[0].y.pop_back();
  EXPECT_THROW(write_svg(figure, dir.path / "x.svg"), InputError);
  figure = two_panels();
  figure.panels[1].series[0].y[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_svg(figure, dir.path / "x.svg"), NumericalError);
  figure = two_panels();
  figure.panels[0].bands[0].low = 3.0;
  EXPECT_THROW(write_svg(figure, dir.path / "x.svg"), InputError);
  figure = two_panels();
  figure.panels[0].series.clear();
  figure.panels[0].bands.clear();
  EXPECT_THROW(write_svg(figure, dir.path / "x.svg"), InputError);
  EXPECT_THROW(write_svg(two_panels(), dir.path / "missing" / "x.svg"), InputError);
  EXPECT_TRUE(fs::is_empty(dir.path));
}

}  // namespace
}  // namespace yieldtrack::report
