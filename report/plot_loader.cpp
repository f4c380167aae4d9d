// The figure API of the report library (report/plot.h), forwarded to the
// module libyieldtrack_plplot.so, loaded at the first figure
// (model/module_loader.h), so that programs load PLplot only when they plot.
#include <yieldtrack/model/module_loader.h>
#include <yieldtrack/report/plot.h>

namespace yieldtrack::report {
namespace {

template <class Entry>
Entry plot_entry(const char* symbol) {
  return reinterpret_cast<Entry>(module_symbol("yieldtrack_plplot", symbol));
}

}  // namespace

PlotSummary write_svg(const Figure& figure, const std::filesystem::path& file) {
  using Entry = void (*)(const Figure*, const std::filesystem::path*, PlotSummary*);
  static const Entry entry = plot_entry<Entry>("yieldtrack_plot_write_svg");
  PlotSummary summary;
  entry(&figure, &file, &summary);
  return summary;
}

PlotSummary validate_figure(const Figure& figure) {
  using Entry = void (*)(const Figure*, PlotSummary*);
  static const Entry entry = plot_entry<Entry>("yieldtrack_plot_validate_figure");
  PlotSummary summary;
  entry(&figure, &summary);
  return summary;
}

Color palette_color(int index) {
  using Entry = void (*)(int, Color*);
  static const Entry entry = plot_entry<Entry>("yieldtrack_plot_palette_color");
  Color color;
  entry(index, &color);
  return color;
}

}  // namespace yieldtrack::report
