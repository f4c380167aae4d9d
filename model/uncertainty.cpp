// The uncertainty box: its rules against the model, its vertices and the
// plant at one of its points.
#include <cmath>
#include <set>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/uncertainty.h>

namespace yieldtrack {

namespace {

constexpr std::size_t kMaxUncertainConstants = 10;

std::string range_text(const UncertainInterval& r) {
  return "[" + format_number(r.lo) + ", " + format_number(r.hi) + "]";
}

// The constants the formulas of mu, k and p use.
std::set<std::string> used_constants(const AgeModel& model) {
  std::set<std::string> used;
  for (const AgeFunction* f : {&model.mortality, &model.birth_kernel, &model.output_weight})
    if (const Expression* tree = f->tree())
      for (const std::string& name : tree->used_constants()) used.insert(name);
  return used;
}

std::string joined(const std::set<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

std::string constant_field(const Uncertainty& u, const std::string& name) {
  return u.source == "fit" ? u.path + ".fit" : u.path + ".constants." + name;
}

void validate_constant(const Uncertainty& u, const AgeModel& model, const std::string& name,
                       const UncertainInterval& range, const std::set<std::string>& used) {
  const std::string field = constant_field(u, name);
  const std::string value =
      u.source == "fit" ? name + " in " + range_text(range) : range_text(range);
  if (!std::isfinite(range.lo) || !std::isfinite(range.hi) || !(range.lo <= range.hi))
    throw InputError(field, value, "an interval [lo, hi] of finite numbers with lo <= hi");
  if (!used.count(name))
    throw InputError(field, value,
                     "\"" + name + "\" is not a constant the model's mu, k or p use (they use " +
                         joined(used) + ")");
  if (model.calibration && model.calibration->constant == name)
    throw InputError(field, value,
                     "\"" + name +
                         "\" is calibrated by the model (calibrate sets it so that D* = " +
                         format_number(model.calibration->equilibrium_dilution) +
                         "), so it is not free to vary; remove the calibration or the interval");
  const double nominal = model.constants.at(name);
  if (!(range.lo <= nominal && nominal <= range.hi))
    throw InputError(field, value,
                     "must contain the model's value " + name + " = " + format_number(nominal) +
                         " (the box is the set of plants the nominal model belongs to)");
}

}  // namespace

void validate(const Uncertainty& u, const AgeModel& model) {
  if (u.constants.empty())
    throw InputError(u.path + ".constants", "{}", "names no constant; give at least one interval");
  if (u.constants.size() > kMaxUncertainConstants)
    throw InputError(u.path + ".constants", std::to_string(u.constants.size()) + " constants",
                     "at most " + std::to_string(kMaxUncertainConstants) +
                         " uncertain constants (the box has 2^n vertices)");
  const std::set<std::string> used = used_constants(model);
  for (const auto& [name, range] : u.constants) validate_constant(u, model, name, range, used);
}

ConstantIntervals box_intervals(const Uncertainty& u) {
  ConstantIntervals box;
  for (const auto& [name, range] : u.constants) box[name] = Interval{range.lo, range.hi};
  return box;
}

AgeModel model_at(const AgeModel& model, const Constants& values) {
  AgeModel plant = model;
  for (AgeFunction* f : {&plant.mortality, &plant.birth_kernel, &plant.output_weight})
    if (const Expression* tree = f->tree())
      *f = AgeFunction::expression(tree->with_constants(values));
  for (const auto& [name, value] : values) plant.constants[name] = value;
  return plant;
}

Constants box_centre(const Uncertainty& u) {
  Constants centre;
  for (const auto& [name, range] : u.constants) centre[name] = 0.5 * (range.lo + range.hi);
  return centre;
}

std::vector<Constants> box_vertices(const Uncertainty& u) {
  std::vector<Constants> vertices(1);
  for (const auto& [name, range] : u.constants) {
    std::vector<Constants> next;
    for (const Constants& v : vertices)
      for (double end : {range.lo, range.hi}) {
        next.push_back(v);
        next.back()[name] = end;
        if (range.lo == range.hi) break;
      }
    vertices = std::move(next);
  }
  return vertices;
}

std::string box_text(const Uncertainty& u) {
  std::string text;
  for (const auto& [name, range] : u.constants)
    text += (text.empty() ? "" : ", ") + name + " \u2208 " + range_text(range);
  return text;
}

std::string plant_text(const Uncertainty& u, const Constants& values) {
  std::string text;
  for (const auto& [name, range] : u.constants)
    if (auto it = values.find(name); it != values.end())
      text += (text.empty() ? "" : ", ") + name + " = " + format_number(it->second);
  return text;
}

}  // namespace yieldtrack
