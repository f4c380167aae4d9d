#include <yieldtrack/model/units.h>

namespace yieldtrack {

std::string with_unit(const std::string& symbol, const std::string& unit) {
  return unit.empty() ? symbol : symbol + " [" + unit + "]";
}

std::string rate_unit(const ModelUnits& units) {
  if (units.time.empty()) return "";
  const bool compound = units.time.find_first_of("/* ") != std::string::npos;
  return compound ? "1/(" + units.time + ")" : "1/" + units.time;
}

std::string flow_unit(const ModelUnits& units) {
  if (units.time.empty() || units.biomass.empty()) return "";
  const std::string rate = rate_unit(units);  // "1/h"
  return units.biomass + rate.substr(1);      // "g/L" + "/h"
}

}  // namespace yieldtrack
