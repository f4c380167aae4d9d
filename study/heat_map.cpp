// The heat map SVG: cells (row 0 at the bottom), axes, colour bar.
#include "study/heat_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <yieldtrack/model/number_text.h>

namespace yieldtrack::study {

namespace {

constexpr int kCellWidth = 72, kCellHeight = 32, kLeft = 120, kTop = 60, kBarWidth = 16;

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

struct Rgb {
  double r, g, b;
};

// Viridis at t in [0, 1], interpolated between nine of its colours.
Rgb viridis(double t) {
  static constexpr std::array<Rgb, 9> anchors{{{68, 1, 84},
                                               {71, 44, 122},
                                               {59, 81, 139},
                                               {44, 113, 142},
                                               {33, 144, 141},
                                               {39, 173, 129},
                                               {92, 200, 99},
                                               {170, 220, 50},
                                               {253, 231, 37}}};
  const double s = std::clamp(t, 0.0, 1.0) * (anchors.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(s), anchors.size() - 2);
  const double f = s - static_cast<double>(i);
  const Rgb &a = anchors[i], &b = anchors[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

std::string hex(const Rgb& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(c.r)),
                static_cast<int>(std::lround(c.g)), static_cast<int>(std::lround(c.b)));
  return text;
}

std::string label(const HeatMap& map, double value) {
  if (map.yes_no) return value != 0 ? "yes" : "no";
  return significant(value, 4);
}

struct Scale {
  double lo = 0, hi = 1;
  double at(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.5; }
};

Scale scale_of(const HeatMap& map) {
  Scale s{HUGE_VAL, -HUGE_VAL};
  for (const auto& c : map.cells)
    if (c) s.lo = std::min(s.lo, *c), s.hi = std::max(s.hi, *c);
  if (!(s.hi >= s.lo)) s = Scale{};
  return s;
}

void cells(std::ostream& svg, const HeatMap& map, const Scale& scale) {
  const std::size_t columns = map.x.size(), rows = map.y.size();
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c) {
      const std::optional<double>& v = map.cells[r * columns + c];
      const int x = kLeft + static_cast<int>(c) * kCellWidth;
      const int y = kTop + static_cast<int>(rows - 1 - r) * kCellHeight;
      const double t = v ? scale.at(*v) : 0;
      svg << "<rect class=\"cell\" x=\"" << x << "\" y=\"" << y << "\" width=\"" << kCellWidth
          << "\" height=\"" << kCellHeight << "\" fill=\"" << (v ? hex(viridis(t)) : "#d9d9d9")
          << "\" stroke=\"white\"/>\n"
          << "<text class=\"cell-label\" x=\"" << x + kCellWidth / 2 << "\" y=\""
          << y + kCellHeight / 2 + 4 << "\" text-anchor=\"middle\" fill=\""
          << (v && t < 0.6 ? "white" : "black") << "\">" << (v ? label(map, *v) : "n/a")
          << "</text>\n";
    }
}

void axes(std::ostream& svg, const HeatMap& map) {
  const int width = static_cast<int>(map.x.size()) * kCellWidth;
  const int height = static_cast<int>(map.y.size()) * kCellHeight;
  for (std::size_t c = 0; c < map.x.size(); ++c)
    svg << "<text class=\"x-tick\" x=\""
        << kLeft + static_cast<int>(c) * kCellWidth + kCellWidth / 2 << "\" y=\""
        << kTop + height + 16 << "\" text-anchor=\"middle\">" << significant(map.x[c])
        << "</text>\n";
  for (std::size_t r = 0; r < map.y.size(); ++r)
    svg << "<text class=\"y-tick\" x=\"" << kLeft - 6 << "\" y=\""
        << kTop + static_cast<int>(map.y.size() - 1 - r) * kCellHeight + kCellHeight / 2 + 4
        << "\" text-anchor=\"end\">" << significant(map.y[r]) << "</text>\n";
  svg << "<text x=\"" << kLeft + width / 2 << "\" y=\"" << kTop + height + 36
      << "\" text-anchor=\"middle\">" << escaped(map.x_label) << "</text>\n"
      << "<text x=\"8\" y=\"" << kTop - 10 << "\">" << escaped(map.y_label) << " (rows)</text>\n";
}

void colour_bar(std::ostream& svg, const HeatMap& map, const Scale& scale) {
  const int x = kLeft + static_cast<int>(map.x.size()) * kCellWidth + 24;
  const int height = static_cast<int>(map.y.size()) * kCellHeight;
  const int steps = 32;
  for (int i = 0; i < steps; ++i)
    svg << "<rect x=\"" << x << "\" y=\"" << kTop + height - (i + 1) * height / steps
        << "\" width=\"" << kBarWidth << "\" height=\"" << height / steps + 1 << "\" fill=\""
        << hex(viridis((i + 0.5) / steps)) << "\"/>\n";
  svg << "<text class=\"bar-max\" x=\"" << x + kBarWidth + 4 << "\" y=\"" << kTop + 10 << "\">"
      << label(map, scale.hi) << "</text>\n"
      << "<text class=\"bar-min\" x=\"" << x + kBarWidth + 4 << "\" y=\"" << kTop + height << "\">"
      << label(map, scale.lo) << "</text>\n";
}

}  // namespace

std::string heat_map_svg(const HeatMap& map) {
  const std::string title = map.metric + " over " + map.x_label + " x " + map.y_label;
  // Text widths estimated at 8 px per character (14 px title) and 7 (12 px).
  const int width = std::max(
      {kLeft + static_cast<int>(map.x.size()) * kCellWidth + 24 + kBarWidth + 90,
       8 * static_cast<int>(title.size()) + 20, 7 * static_cast<int>(map.y_label.size()) + 80});
  const int height = kTop + static_cast<int>(map.y.size()) * kCellHeight + 50;
  const Scale scale = scale_of(map);
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">"
      << escaped(title) << "</text>\n";
  cells(svg, map, scale);
  axes(svg, map);
  colour_bar(svg, map, scale);
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace yieldtrack::study
