#include <plstream.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/report/plot.h>

namespace yieldtrack::report {
namespace {

namespace fs = std::filesystem;

constexpr int kBackground = 0;
constexpr int kBlack = 1;
constexpr int kGrid = 2;
constexpr int kFirstItem = 3;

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

class PanelDrawer {
 public:
  PanelDrawer(plstream& pls, const PreparedPanel& prepared, double right_edge)
      : pls_(pls), prepared_(prepared), panel_(prepared.panel), right_edge_(right_edge) {}

  void draw() {
    pls_.adv(0);
    pls_.vpor(0.08, right_edge_, 0.15, 0.88);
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

  void draw_axes() {
    pls_.width(0.6);
    pls_.col0(kGrid);
    // Log axes (PLplot labels every decade) spanning many decades: no minor ticks.
    const bool y_minor = !(panel_.log_y && prepared_.y_max - prepared_.y_min > 8.0);
    pls_.box("g", 0.0, 0, panel_.log_y ? "gl" : "g", 0.0, 0);
    pls_.width(1.2);
    pls_.col0(kBlack);
    const std::string y_options =
        std::string(y_minor ? "bcnst" : "bcnt") + (panel_.log_y ? "lv" : "v");
    pls_.box("bcnst", 0.0, 0, y_options.c_str(), 0.0, 0);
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

  void draw_legend() {
    for (const std::string& note : panel_.notes) legend_.push_back({PL_LEGEND_NONE, note});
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
    pls_.legend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                PL_POSITION_SUBPAGE | PL_POSITION_INSIDE | PL_POSITION_RIGHT, 0.01, 0.0, 0.07,
                kBackground, kBlack, 1, 0, 0, static_cast<PLINT>(n), options.data(), 0.6, 0.75, 1.8,
                0.0, text_colors.data(), text_pointers.data(), colors.data(), patterns.data(),
                box_scales.data(), box_widths.data(), colors.data(), styles.data(), widths.data(),
                nullptr, nullptr, nullptr, nullptr);
  }

  plstream& pls_;
  const PreparedPanel& prepared_;
  const Panel& panel_;
  double right_edge_;
  PLINT next_index_ = kFirstItem;
  int palette_next_ = 0;
  std::vector<LegendEntry> legend_;
};

// The right edge of every plot: room for the longest legend line (a
// character-count estimate), the same in all panels so the axes align.
double plot_right_edge(const std::vector<PreparedPanel>& panels) {
  std::size_t longest = 0;
  for (const PreparedPanel& p : panels) {
    for (const Series& s : p.panel.series) longest = std::max(longest, s.label.size());
    for (const Band& b : p.panel.bands) longest = std::max(longest, b.label.size());
    for (const HLine& h : p.panel.hlines) longest = std::max(longest, h.label.size());
    for (const std::string& n : p.panel.notes) longest = std::max(longest, n.size());
  }
  return std::clamp(0.85 - 0.0085 * static_cast<double>(longest), 0.45, 0.68);
}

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
  pls.schr(3.9, 1.0);  // mm; fixed, so text does not grow when there are fewer panels
  const double right_edge = plot_right_edge(panels);
  for (const PreparedPanel& p : panels) PanelDrawer(pls, p, right_edge).draw();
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
