// A small typed figure API on top of PLplot's SVG driver.
//
// A Figure is a column of Panels (PLplot subpages); a Panel holds line
// Series, horizontal Bands (filled y-ranges such as a capacity band) and
// horizontal reference lines (D_min, D_max). Every item with a label gets a
// legend entry; the legend sits under the axes, in up to three columns, so
// that it never hides data and the plot uses the full width. Style: white
// background, black axes and text readable at column width, one colour per
// item, report-sized lines. Line series are thinned before drawing
// (Douglas-Peucker, a quarter pixel): the SVG holds no more points than the
// eye can resolve.
//
// Inputs are checked before PLplot sees them (PLplot prints to stderr and may
// exit on bad input): empty or mismatched series and non-finite values are an
// InputError; on a log axis, values <= 0 are clipped to a floor and the clip
// is reported (a legend note and PlotSummary::warnings).
//
// Thread safety: the figure types are plain values; write_svg may be called
// from any thread (on distinct files): PLplot keeps a process-wide current
// stream, so drawing holds one library-wide lock and figures are drawn one at
// a time (their preparation and checks run in parallel).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace yieldtrack::report {

struct Color {
  int r = 0, g = 0, b = 0;  // 0..255
};

enum class LineStyle { kSolid, kDashed, kDotted };

struct Series {
  std::string label;  // legend text; empty: no legend entry
  std::vector<double> x, y;
  std::optional<Color> color;  // default: the next palette colour
  LineStyle style = LineStyle::kSolid;
  double width = 2.0;    // in SVG pixels
  bool markers = false;  // draw each point as a circle (a scatter) instead of a line
};

// The region low <= y <= high across the whole x range, filled in a light colour.
struct Band {
  std::string label;
  double low = 0.0, high = 0.0;
  std::optional<Color> color;  // default: a light tint of the next palette colour
};

struct HLine {
  std::string label;
  double y = 0.0;
  std::optional<Color> color;  // default: dark grey
  LineStyle style = LineStyle::kDashed;
  double width = 1.5;
};

struct Panel {
  std::string title, x_label, y_label;
  bool log_y = false;
  // Log axis: values <= log_floor (or <= 0) are drawn at the floor.
  // 0 = automatic: 1e-3 times the smallest positive value shown.
  double log_floor = 0.0;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::vector<HLine> hlines;
  std::vector<std::string> notes;  // extra legend lines without a symbol
};

struct Figure {
  std::vector<Panel> panels;  // drawn top to bottom
  int width = 1000;           // SVG pixels
  int panel_height = 380;     // SVG pixels per panel
};

struct PlotSummary {
  std::vector<std::string> warnings;  // e.g. clipped values on a log axis
};

// Writes the figure as SVG, atomically (a temporary file in the same folder,
// then a rename). Throws InputError for invalid figures (see above).
PlotSummary write_svg(const Figure& figure, const std::filesystem::path& file);

// Checks a figure without drawing it; returns the warnings write_svg would give.
PlotSummary validate_figure(const Figure& figure);

// The default palette (colour-blind friendly, Tableau 10 order).
Color palette_color(int index);

}  // namespace yieldtrack::report
