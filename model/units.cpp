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

std::string value_with_unit(const std::string& number, const std::string& unit) {
  return unit.empty() ? number : number + " " + unit;
}

std::string units_line(const ModelUnits& units) {
  std::string line;
  const auto add = [&line](const std::string& part) { line += (line.empty() ? "" : ", ") + part; };
  if (!units.time.empty()) add("t in " + units.time);
  if (!units.biomass.empty()) add("y in " + units.biomass);
  if (!units.time.empty()) add("rates (D, D*, L, r) in " + rate_unit(units));
  return line.empty() ? line : "units: " + line;
}

}  // namespace yieldtrack
