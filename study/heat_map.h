// A heat map of one metric over a two-parameter grid, as SVG: one cell per
// case, coloured by the metric on a perceptually uniform scale (viridis, dark
// = low, bright = high) with the value printed in it (4 significant digits,
// "yes"/"no" for yes/no metrics, "n/a" where the case has no value), the
// parameter values on the axes and a colour bar with the range.
//
// Thread safety: a pure function; safe to call from any thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace yieldtrack::study {

struct HeatMap {
  std::string metric, x_label, y_label;
  std::vector<double> x, y;                  // column and row values, ascending
  std::vector<std::optional<double>> cells;  // cells[row * x.size() + column]
  bool yes_no = false;                       // values 1/0 read "yes"/"no"
};

std::string heat_map_svg(const HeatMap& map);

}  // namespace yieldtrack::study
