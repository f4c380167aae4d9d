// Entry points of the module libyieldtrack_plplot.so (report/plot.cpp linked
// with PLplot); report/plot_loader.cpp opens it at the first figure.
#include <yieldtrack/report/plot.h>

namespace report = yieldtrack::report;

extern "C" {

__attribute__((visibility("default"))) void yieldtrack_plot_write_svg(
    const report::Figure* figure, const std::filesystem::path* file, report::PlotSummary* summary) {
  *summary = report::write_svg(*figure, *file);
}

__attribute__((visibility("default"))) void yieldtrack_plot_validate_figure(
    const report::Figure* figure, report::PlotSummary* summary) {
  *summary = report::validate_figure(*figure);
}

__attribute__((visibility("default"))) void yieldtrack_plot_palette_color(int index,
                                                                          report::Color* color) {
  *color = report::palette_color(index);
}

}  // extern "C"
