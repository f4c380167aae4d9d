// The units a model's numbers are in, for people: {"time": "h", "biomass": "g/L"}
// in the model JSON. yieldtrack computes in whatever units the model's
// constants are written in; the units only label axes, tables and results
// ("t [h]", "y [g/L]", "D [1/h]") and the
// terminal reports ("settling time (1 %): 1.83 h"). Either may be empty (unknown): the label is
// then the bare symbol.
//
// Thread safety: a value type and pure functions; safe from any thread.
#pragma once

#include <string>

namespace yieldtrack {

struct ModelUnits {
  std::string time;     // of t, A and 1/D
  std::string biomass;  // of y = <p, x>
};

// "t [h]" or "t" when `unit` is empty.
std::string with_unit(const std::string& symbol, const std::string& unit);
// The unit of a rate (D, D*, y'/y): "1/h", or "" when the time unit is unknown.
std::string rate_unit(const ModelUnits& units);
// The unit of a harvest rate D y: "g/L/h", or "" unless both units are known.
std::string flow_unit(const ModelUnits& units);
// A number in running text: "1.83 h", or "1.83" when `unit` is empty.
std::string value_with_unit(const std::string& number, const std::string& unit);
// The line a terminal report prints under its title, so that every number
// below it has a unit: "units: t in h, y in g/L, rates (D, D*, L, r) in 1/h";
// "" when the model names no unit.
std::string units_line(const ModelUnits& units);
// Axis and column labels.
inline std::string time_label(const ModelUnits& u) { return with_unit("t", u.time); }
inline std::string rate_label(const std::string& symbol, const ModelUnits& u) {
  return with_unit(symbol, rate_unit(u));
}
inline std::string biomass_label(const std::string& symbol, const ModelUnits& u) {
  return with_unit(symbol, u.biomass);
}

}  // namespace yieldtrack
