#include <plstream.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/report/plot.h>

namespace yieldtrack::report {
namespace {

namespace fs = std::filesystem;

constexpr int kBackground = 0;
constexpr int kBlack = 1;
constexpr int kGrid = 2;
constexpr int kFirstItem = 3;
// The plot area of a panel, as fractions of its subpage: full width, the
// legend under the axes (its rows push the bottom up).
constexpr double kPlotLeft = 0.085, kPlotRight = 0.98, kPlotTop = 0.90;
constexpr double kPlotWidth = kPlotRight - kPlotLeft, kPlotHeight = 0.55;  // thinning scale
constexpr double kCharacterMm = 4.6;  // text height (PLplot mm)

Color lighten(Color c, double amount) {
  auto mix = [amount](int v) { return static_cast<int>(std::lround(v + (255 - v) * amount)); };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

// PLplot treats '#' as the start of an escape sequence.
std::string escape_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '#') out += '#';
  }
  return out;
}

PLINT line_style_code(LineStyle style) {
  switch (style) {
    case LineStyle::kDashed:
      return 3;
    case LineStyle::kDotted:
      return 2;
    case LineStyle::kSolid:
      break;
  }
  return 1;
}

std::string item_path(int panel, const char* kind, std::size_t index) {
  return "figure.panels[" + std::to_string(panel) + "]." + kind + "[" + std::to_string(index) + "]";
}

void require_finite(double value, const std::string& path) {
  if (!std::isfinite(value)) {
    throw NumericalError(path + " = " + format_number(value) + ": plot data must be finite");
  }
}

// A panel in drawing coordinates (log10 of y on a log axis), with its ranges.
struct PreparedPanel {
  Panel panel;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

void check_structure(const Panel& panel, int index) {
  const std::string base = "figure.panels[" + std::to_string(index) + "]";
  if (panel.series.empty()) throw InputError(base + ".series", "[]", "a panel needs a series");
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const Series& s = panel.series[i];
    const std::string path = item_path(index, "series", i);
    if (s.x.size() != s.y.size()) {
      throw InputError(path,
                       std::to_string(s.x.size()) + " x, " + std::to_string(s.y.size()) + " y",
                       "x and y must have the same length");
    }
    if (s.x.size() < 2) {
      throw InputError(path, std::to_string(s.x.size()) + " points", "needs at least 2 points");
    }
    if (!(s.width > 0.0)) throw InputError(path + ".width", format_number(s.width), "must be > 0");
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      require_finite(s.x[k], path + ".x[" + std::to_string(k) + "]");
      require_finite(s.y[k], path + ".y[" + std::to_string(k) + "]");
    }
  }
  for (std::size_t i = 0; i < panel.bands.size(); ++i) {
    const Band& b = panel.bands[i];
    const std::string path = item_path(index, "bands", i);
    require_finite(b.low, path + ".low");
    require_finite(b.high, path + ".high");
    if (b.low > b.high) {
      throw InputError(path, format_number(b.low) + " > " + format_number(b.high),
                       "a band needs low <= high");
    }
  }
  for (std::size_t i = 0; i < panel.hlines.size(); ++i) {
    require_finite(panel.hlines[i].y, item_path(index, "hlines", i) + ".y");
  }
  if (panel.log_y && !(panel.log_floor >= 0.0 && std::isfinite(panel.log_floor))) {
    throw InputError(base + ".log_floor", format_number(panel.log_floor), "must be >= 0");
  }
}

double smallest_positive(const Panel& panel) {
  double smallest = std::numeric_limits<double>::infinity();
  auto consider = [&smallest](double v) {
    if (v > 0.0) smallest = std::min(smallest, v);
  };
  for (const Series& s : panel.series) std::for_each(s.y.begin(), s.y.end(), consider);
  for (const HLine& h : panel.hlines) consider(h.y);
  for (const Band& b : panel.bands) consider(b.high);
  return smallest;
}

// Replaces y by log10(max(y, floor)), counting the clipped values.
void to_log_axis(Panel& panel, int index, std::vector<std::string>& warnings) {
  double floor = panel.log_floor;
  if (floor == 0.0) {
    const double smallest = smallest_positive(panel);
    if (!std::isfinite(smallest)) {
      throw InputError("figure.panels[" + std::to_string(index) + "]", panel.title,
                       "a log axis needs positive values");
    }
    floor = 1e-3 * smallest;
  }
  std::size_t clipped = 0;
  auto map = [floor, &clipped](double v) {
    if (v < floor) ++clipped;
    return std::log10(std::max(v, floor));
  };
  for (Series& s : panel.series) std::transform(s.y.begin(), s.y.end(), s.y.begin(), map);
  for (Band& b : panel.bands) {
    b.low = std::log10(std::max(b.low, floor));
    b.high = std::log10(std::max(b.high, floor));
  }
  std::vector<HLine> kept;
  for (HLine h : panel.hlines) {
    if (h.y <= 0.0) {
      warnings.push_back("panel '" + panel.title + "': line '" + h.label + "' at " +
                         format_number(h.y) + " omitted on the log axis");
      continue;
    }
    h.y = std::log10(h.y);
    kept.push_back(h);
  }
  panel.hlines = kept;
  if (clipped > 0) {
    const std::string note = std::to_string(clipped) + " values < " + format_number(floor) +
                             " drawn at " + format_number(floor);
    warnings.push_back("panel '" + panel.title + "': " + note);
    panel.notes.push_back(note);
  }
}

void pad_range(double& low, double& high, double minimum_half_width) {
  if (high - low < 1e-12 * std::max(1.0, std::abs(high))) {
    const double half = std::max(minimum_half_width, 0.05 * std::abs(high));
    low -= half;
    high += half;
    return;
  }
  const double pad = 0.05 * (high - low);
  low -= pad;
  high += pad;
}

// Douglas-Peucker in pixel units: drops the points of a polyline that lie
// within `tolerance` pixels of the line through the points kept around them.
std::vector<std::size_t> simplified(const Series& s, double x_scale, double y_scale,
                                    double tolerance) {
  const std::size_t n = s.x.size();
  std::vector<bool> keep(n, false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double ax = s.x[a] * x_scale, ay = s.y[a] * y_scale;
    const double dx = s.x[b] * x_scale - ax, dy = s.y[b] * y_scale - ay;
    const double length = std::hypot(dx, dy);
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double px = s.x[k] * x_scale - ax, py = s.y[k] * y_scale - ay;
      const double d = length > 0 ? std::abs(px * dy - py * dx) / length : std::hypot(px, py);
      if (d > worst) worst = d, at = k;
    }
    if (worst > tolerance) {
      keep[at] = true;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(k);
  return out;
}

// Thins every line series to what a screen resolves (a quarter pixel).
void thin(PreparedPanel& p, const Figure& figure) {
  const double x_scale = kPlotWidth * figure.width / (p.x_max - p.x_min);
  const double y_scale = kPlotHeight * figure.panel_height / (p.y_max - p.y_min);
  for (Series& s : p.panel.series) {
    if (s.markers || s.x.size() < 3) continue;
    const std::vector<std::size_t> kept = simplified(s, x_scale, y_scale, 0.25);
    std::vector<double> x, y;
    for (std::size_t k : kept) x.push_back(s.x[k]), y.push_back(s.y[k]);
    s.x = std::move(x), s.y = std::move(y);
  }
}

PreparedPanel prepare(const Panel& input, int index, std::vector<std::string>& warnings) {
  check_structure(input, index);
  PreparedPanel out{input};
  if (out.panel.log_y) to_log_axis(out.panel, index, warnings);
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (const Series& s : out.panel.series) {
    auto [xl, xh] = std::minmax_element(s.x.begin(), s.x.end());
    auto [yl, yh] = std::minmax_element(s.y.begin(), s.y.end());
    x_min = std::min(x_min, *xl);
    x_max = std::max(x_max, *xh);
    y_min = std::min(y_min, *yl);
    y_max = std::max(y_max, *yh);
  }
  for (const Band& b : out.panel.bands) {
    y_min = std::min(y_min, b.low);
    y_max = std::max(y_max, b.high);
  }
  for (const HLine& h : out.panel.hlines) {
    y_min = std::min(y_min, h.y);
    y_max = std::max(y_max, h.y);
  }
  if (x_max <= x_min) {
    x_min -= 0.5;
    x_max += 0.5;
  }
  pad_range(y_min, y_max, out.panel.log_y ? 0.5 : 0.5);
  out.x_min = x_min;
  out.x_max = x_max;
  out.y_min = y_min;
  out.y_max = y_max;
  return out;
}

// One legend entry with everything pllegend needs for it.
struct LegendEntry {
  PLINT option = PL_LEGEND_NONE;
  std::string text;
  PLINT color = kBlack;
  PLINT style = 1;
  PLFLT width = 1.0;
};

// The legend under the plot: columns by the longest text, rows to hold every entry.
struct LegendLayout {
  int columns = 1, rows = 0;
  double plot_bottom = 0.15;  // fraction of the subpage
};

// Entries with a symbol; notes are written inside the plot, top right.
std::size_t legend_entries(const Panel& panel) {
  std::size_t n = 0;
  for (const Series& s : panel.series) n += !s.label.empty();
  for (const Band& b : panel.bands) n += !b.label.empty();
  for (const HLine& h : panel.hlines) n += !h.label.empty();
  return n;
}

std::size_t longest_label(const Panel& panel) {
  std::size_t longest = 0;
  for (const Series& s : panel.series) longest = std::max(longest, s.label.size());
  for (const Band& b : panel.bands) longest = std::max(longest, b.label.size());
  for (const HLine& h : panel.hlines) longest = std::max(longest, h.label.size());
  return longest;
}

// Columns by the panel's longest label (PLplot's own estimate of a legend
// column, which centres the legend, is up to 12 px per character at the
// legend's text scale plus the line sample: a narrower estimate makes the
// legend wider than the page and cuts off its first column); the plot's
// bottom is the same in every panel (the most rows).
LegendLayout legend_layout(const Panel& panel, const std::vector<PreparedPanel>& panels,
                           const Figure& figure) {
  auto columns_of = [&figure](const Panel& p) {
    const double column_px = 12.0 * static_cast<double>(longest_label(p)) + 70.0;
    return std::clamp(static_cast<int>(figure.width * 0.95 / column_px), 1, 3);
  };
  auto rows_of = [&](const Panel& p) {
    const int columns = columns_of(p);
    return static_cast<int>((legend_entries(p) + columns - 1) / columns);
  };
  int most = 0;
  for (const PreparedPanel& p : panels) most = std::max(most, rows_of(p.panel));
  LegendLayout layout;
  layout.columns = columns_of(panel);
  layout.rows = rows_of(panel);
  const double row = 26.0 / figure.panel_height;  // one legend row
  layout.plot_bottom = std::min(0.55, 0.19 + row * most);
  return layout;
}

class PanelDrawer {
 public:
  PanelDrawer(plstream& pls, const PreparedPanel& prepared, LegendLayout layout)
      : pls_(pls), prepared_(prepared), panel_(prepared.panel), layout_(layout) {}

  void draw() {
    pls_.adv(0);
    pls_.vpor(kPlotLeft, kPlotRight, layout_.plot_bottom, kPlotTop);
    pls_.wind(prepared_.x_min, prepared_.x_max, prepared_.y_min, prepared_.y_max);
    draw_bands();
    draw_axes();
    draw_hlines();
    draw_series();
    draw_legend();
  }

 private:
  PLINT take_color(const Color& c) {
    const PLINT index = next_index_++;
    pls_.scol0(index, c.r, c.g, c.b);
    return index;
  }

  // Labels of a log axis (world y = log10 of the value): 10^k at every `step`-th decade.
  static void log_label(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer data) {
    const int step = *static_cast<const int*>(data);
    const long k = std::lround(value);
    if (axis == PL_Y_AXIS && k % step == 0) {
      std::snprintf(label, static_cast<std::size_t>(length), "10#u%ld#d", k);
    } else if (axis == PL_Y_AXIS) {
      label[0] = '\0';
    } else {
      std::snprintf(label, static_cast<std::size_t>(length), "%g", value);
    }
  }

  void draw_axes() {
    pls_.width(0.6);
    pls_.col0(kGrid);
    // A log axis has a tick at every decade and labels every decade, or every
    // 2nd, 3rd... when there are many (readable fonts leave no room for more).
    const double decades = prepared_.y_max - prepared_.y_min;
    log_step_ = std::max(1, static_cast<int>(std::ceil(decades / 6.0)));
    const double y_tick = panel_.log_y ? 1.0 : 0.0;
    pls_.box("g", 0.0, 0, "g", y_tick, 0);
    pls_.width(1.2);
    pls_.col0(kBlack);
    if (panel_.log_y) pls_.slabelfunc(&PanelDrawer::log_label, &log_step_);
    pls_.box("bcnst", 0.0, 0, panel_.log_y ? "bcntov" : "bcnstv", y_tick, 0);
    if (panel_.log_y) pls_.slabelfunc(nullptr, nullptr);
    pls_.lab(escape_text(panel_.x_label).c_str(), escape_text(panel_.y_label).c_str(),
             escape_text(panel_.title).c_str());
  }

  void draw_bands() {
    for (const Band& b : panel_.bands) {
      const Color fill = b.color ? *b.color : lighten(palette_color(palette_next_++), 0.75);
      const PLINT index = take_color(fill);
      const double low = std::max(b.low, prepared_.y_min);
      const double high = std::min(b.high, prepared_.y_max);
      if (high > low) {
        const PLFLT xs[4] = {prepared_.x_min, prepared_.x_max, prepared_.x_max, prepared_.x_min};
        const PLFLT ys[4] = {low, low, high, high};
        pls_.col0(index);
        pls_.fill(4, xs, ys);
      }
      if (!b.label.empty()) {
        legend_.push_back({PL_LEGEND_COLOR_BOX, b.label, index, 1, 1.0});
      }
    }
  }

  void draw_hlines() {
    for (const HLine& h : panel_.hlines) {
      const PLINT index = take_color(h.color ? *h.color : Color{80, 80, 80});
      const PLFLT xs[2] = {prepared_.x_min, prepared_.x_max};
      const PLFLT ys[2] = {h.y, h.y};
      stroke(index, line_style_code(h.style), h.width, 2, xs, ys);
      if (!h.label.empty()) {
        legend_.push_back({PL_LEGEND_LINE, h.label, index, line_style_code(h.style), h.width});
      }
    }
  }

  void draw_series() {
    for (const Series& s : panel_.series) {
      const PLINT index = take_color(s.color ? *s.color : palette_color(palette_next_++));
      if (s.markers) {
        pls_.col0(index);
        pls_.width(1.0);
        pls_.poin(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data(), 4);  // open circles
        if (!s.label.empty()) legend_.push_back({PL_LEGEND_COLOR_BOX, s.label, index, 1, 1.0});
        continue;
      }
      stroke(index, line_style_code(s.style), s.width, static_cast<PLINT>(s.x.size()), s.x.data(),
             s.y.data());
      if (!s.label.empty()) {
        legend_.push_back({PL_LEGEND_LINE, s.label, index, line_style_code(s.style), s.width});
      }
    }
    pls_.lsty(1);
  }

  void stroke(PLINT color, PLINT style, double width, PLINT n, const PLFLT* x, const PLFLT* y) {
    pls_.col0(color);
    pls_.lsty(style);
    pls_.width(width);
    pls_.line(n, x, y);
  }

  // Notes (no symbol) right-aligned inside the plot's top right corner.
  void draw_notes() {
    pls_.col0(kBlack);
    for (std::size_t i = 0; i < panel_.notes.size(); ++i) {
      pls_.mtex("t", -1.5 - 1.3 * static_cast<double>(i), 0.99, 1.0,
                escape_text(panel_.notes[i]).c_str());
    }
  }

  void draw_legend() {
    draw_notes();
    if (legend_.empty()) return;
    const std::size_t n = legend_.size();
    std::vector<PLINT> options(n), colors(n), styles(n), text_colors(n, kBlack), patterns(n, 0);
    std::vector<PLFLT> widths(n), box_scales(n, 0.8), box_widths(n, 1.0);
    std::vector<std::string> texts(n);
    std::vector<const char*> text_pointers(n);
    for (std::size_t i = 0; i < n; ++i) {
      options[i] = legend_[i].option;
      colors[i] = legend_[i].color;
      styles[i] = legend_[i].style;
      widths[i] = legend_[i].width;
      texts[i] = escape_text(legend_[i].text);
      text_pointers[i] = texts[i].c_str();
    }
    PLFLT legend_width = 0, legend_height = 0;
    pls_.width(1.0);
    pls_.lsty(1);
    const PLINT columns = std::min<PLINT>(layout_.columns, static_cast<PLINT>(n));
    const PLINT rows = static_cast<PLINT>((n + columns - 1) / columns);
    pls_.legend(&legend_width, &legend_height, PL_LEGEND_ROW_MAJOR,
                PL_POSITION_SUBPAGE | PL_POSITION_INSIDE | PL_POSITION_BOTTOM, 0.0, 0.01, 0.05,
                kBackground, kBlack, 1, rows, columns, static_cast<PLINT>(n), options.data(), 0.6,
                0.9, 1.6, 0.0, text_colors.data(), text_pointers.data(), colors.data(),
                patterns.data(), box_scales.data(), box_widths.data(), colors.data(), styles.data(),
                widths.data(), nullptr, nullptr, nullptr, nullptr);
  }

  plstream& pls_;
  const PreparedPanel& prepared_;
  const Panel& panel_;
  LegendLayout layout_;
  int log_step_ = 1;
  PLINT next_index_ = kFirstItem;
  int palette_next_ = 0;
  std::vector<LegendEntry> legend_;
};

int items_in(const Panel& panel) {
  return static_cast<int>(panel.series.size() + panel.bands.size() + panel.hlines.size());
}

// The one lock every figure of the library holds while PLplot draws it:
// PLplot keeps a process-wide current stream, so two figures drawn at once
// would draw into each other's streams.
std::mutex& plplot_lock() {
  static std::mutex lock;
  return lock;
}

void render(const std::vector<PreparedPanel>& panels, const Figure& figure, const fs::path& file) {
  int most_items = 0;
  for (const PreparedPanel& p : panels) most_items = std::max(most_items, items_in(p.panel));
  const std::lock_guard<std::mutex> serialised(plplot_lock());  // held until the stream ends
  plstream pls;  // its own PLplot stream, drawn under the lock
  pls.sdev("svg");
  pls.sfnam(file.string().c_str());
  pls.spage(0.0, 0.0, figure.width, figure.panel_height * static_cast<int>(panels.size()), 0, 0);
  pls.ssub(1, static_cast<PLINT>(panels.size()));
  pls.scmap0n(kFirstItem + most_items + 1);
  pls.scolbg(255, 255, 255);
  pls.init();
  pls.scol0(kBlack, 0, 0, 0);
  pls.scol0(kGrid, 225, 225, 225);
  pls.schr(kCharacterMm, 1.0);  // mm; fixed, so text does not grow when there are fewer panels
  for (const PreparedPanel& p : panels)
    PanelDrawer(pls, p, legend_layout(p.panel, panels, figure)).draw();
}

// PLplot's SVG driver writes every dash of a dashed line as a <polyline> of
// its own (~150 bytes each). Consecutive polylines with the same stroke are
// merged into one <path> (one "M" per polyline): the same drawing, a fraction
// of the size.
struct Polyline {
  std::string style, points;  // the attributes before points="..."; the points
};

std::optional<Polyline> parse_polyline(const std::string& svg, std::size_t at, std::size_t& end) {
  static const std::string open = "<polyline", key = "points=\"";
  if (svg.compare(at, open.size(), open) != 0) return std::nullopt;
  end = svg.find("/>", at);
  const std::size_t p = svg.find(key, at);
  if (end == std::string::npos || p == std::string::npos || p > end) return std::nullopt;
  const std::size_t close = svg.find('"', p + key.size());
  if (close == std::string::npos || close > end) return std::nullopt;
  end += 2;
  return Polyline{svg.substr(at + open.size(), p - at - open.size()),
                  svg.substr(p + key.size(), close - p - key.size())};
}

std::string compact_svg(const std::string& svg) {
  std::string out;
  out.reserve(svg.size() / 2);
  std::size_t i = 0;
  while (i < svg.size()) {
    const std::size_t at = svg.find("<polyline", i);
    if (at == std::string::npos) break;
    out.append(svg, i, at - i);
    std::size_t end = 0;
    std::optional<Polyline> first = parse_polyline(svg, at, end);
    if (!first) {
      out.append(svg, at, 9);
      i = at + 9;
      continue;
    }
    std::string d = "M" + first->points;
    for (;;) {  // the following polylines with the same style
      const std::size_t next = svg.find_first_not_of(" \t\r\n", end);
      std::size_t next_end = 0;
      const std::optional<Polyline> more =
          next == std::string::npos ? std::nullopt : parse_polyline(svg, next, next_end);
      if (!more || more->style != first->style) break;
      d += " M" + more->points;
      end = next_end;
    }
    out += "<path" + first->style + "d=\"" + d + "\"/>";
    i = end;
  }
  out.append(svg, i, std::string::npos);
  return out;
}

void compact_svg_file(const fs::path& file) {
  std::string svg;
  {
    std::ifstream in(file, std::ios::binary);
    svg.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string compact = compact_svg(svg);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << compact;
}

void check_figure_size(const Figure& figure) {
  if (figure.panels.empty()) throw InputError("figure.panels", "[]", "a figure needs a panel");
  if (figure.width < 200 || figure.width > 10000) {
    throw InputError("figure.width", std::to_string(figure.width), "must be in [200, 10000]");
  }
  if (figure.panel_height < 100 || figure.panel_height > 10000) {
    throw InputError("figure.panel_height", std::to_string(figure.panel_height),
                     "must be in [100, 10000]");
  }
}

std::vector<PreparedPanel> prepare_all(const Figure& figure, PlotSummary& summary) {
  check_figure_size(figure);
  std::vector<PreparedPanel> prepared;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    prepared.push_back(prepare(figure.panels[i], static_cast<int>(i), summary.warnings));
    thin(prepared.back(), figure);
  }
  return prepared;
}

}  // namespace

Color palette_color(int index) {
  static constexpr Color kPalette[] = {
      {31, 119, 180}, {214, 39, 40},   {44, 160, 44},   {255, 127, 14}, {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  constexpr int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((index % n) + n) % n];
}

PlotSummary validate_figure(const Figure& figure) {
  PlotSummary summary;
  prepare_all(figure, summary);
  return summary;
}

PlotSummary write_svg(const Figure& figure, const fs::path& file) {
  PlotSummary summary;
  const std::vector<PreparedPanel> prepared = prepare_all(figure, summary);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) {
    throw InputError(file.string(), "", "the output folder does not exist");
  }
  fs::path temporary = file;
  temporary += ".tmp" + std::to_string(::getpid());
  {
    // PLplot exits the process when it cannot open its file: make sure it can.
    std::ofstream probe(temporary, std::ios::trunc);
    if (!probe) throw InputError(file.string(), "", "cannot write the output file");
  }
  render(prepared, figure, temporary);
  compact_svg_file(temporary);
  std::error_code ec;
  if (fs::file_size(temporary, ec) == 0 || ec) {
    fs::remove(temporary, ec);
    throw NumericalError("PLplot wrote no SVG output for " + file.string());
  }
  fs::rename(temporary, file, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw InputError(file.string(), "", "cannot move the output into place: " + ec.message());
  }
  return summary;
}

}  // namespace yieldtrack::report
