// The uncertainty block: intervals as written, or the box of a fit result.
#include <cmath>

#include <yieldtrack/io/uncertainty_json.h>

namespace yieldtrack::io {

namespace {

UncertainInterval interval_of(const Json& json, const std::string& path) {
  const std::vector<double> v = as_numbers(json, path);
  if (v.size() != 2) throw InputError(path, brief(json), "must be an interval [lo, hi]");
  return {v[0], v[1]};
}

// Both ends of a [lo, hi] pair that are numbers, or nothing.
std::optional<UncertainInterval> numeric_pair(const Json* json) {
  if (!json || !json->is_array() || json->size() != 2) return std::nullopt;
  if (!(*json)[0].is_number() || !(*json)[1].is_number()) return std::nullopt;
  return UncertainInterval{(*json)[0].get<double>(), (*json)[1].get<double>()};
}

const Json* member(const Json& json, const char* key) {
  return json.is_object() && json.contains(key) ? &json.at(key) : nullptr;
}

// The estimates of a fit result as a box.
void read_fit_box(const Json& result, const std::string& field, Uncertainty& u) {
  const Json* estimates = member(result, "estimates");
  if (!estimates || !estimates->is_object())
    throw InputError(field, "\"" + u.fit + "\"",
                     "is not a result of yieldtrack fit (no \"estimates\" object)");
  const Json* profile_only = member(result, "profile_constants");
  for (const auto& [name, estimate] : estimates->items()) {
    if (profile_only && profile_only->is_object() && profile_only->contains(name)) continue;
    if (auto profile = numeric_pair(member(estimate, "profile_interval_95"))) {
      u.constants[name] = *profile, u.intervals[name] = "profile_interval_95";
    } else if (auto wald = numeric_pair(member(estimate, "interval_95"))) {
      u.constants[name] = *wald, u.intervals[name] = "interval_95";
    } else {
      throw InputError(field, "\"" + u.fit + "\"",
                       "gives no 95 % interval for " + name +
                           " (interval_95 and profile_interval_95 have a null end: the data "
                           "do not determine it); give its interval under \"constants\"");
    }
  }
  if (u.constants.empty())
    throw InputError(field, "\"" + u.fit + "\"", "estimates no constant of the model");
}

}  // namespace

Uncertainty parse_uncertainty(const Json& json, const std::filesystem::path& base_dir,
                              const std::string& path) {
  ObjectReader r(json, path);
  Uncertainty u;
  u.path = path;
  if (r.has("constants") == r.has("fit"))
    throw InputError(path, brief(json), "give either \"constants\" or \"fit\"");
  if (const Json* constants = r.optional("constants")) {
    ObjectReader c(*constants, r.child_path("constants"));
    for (const auto& [name, value] : constants->items())
      u.constants[name] = interval_of(c.required(name), c.child_path(name));
    c.finish();
    r.finish();
    return u;
  }
  u.source = "fit";
  u.fit = r.required_string("fit");
  u.level = r.optional_number("level", 0.95);
  r.finish();
  if (u.level != 0.95)
    throw InputError(r.child_path("level"), format_number(u.level),
                     "a fit result has 95 % intervals only (interval_95 and "
                     "profile_interval_95): the level must be 0.95");
  const std::filesystem::path file = base_dir / u.fit;
  read_fit_box(read_json_file(file), r.child_path("fit"), u);
  return u;
}

Json uncertainty_json(const Uncertainty& u) {
  Json constants = Json::object();
  for (const auto& [name, range] : u.constants) constants[name] = {range.lo, range.hi};
  Json out{{"source", u.source}, {"constants", constants}};
  if (u.source == "fit") {
    out["fit"] = u.fit;
    out["level"] = u.level;
    out["intervals"] = u.intervals;
  }
  return out;
}

}  // namespace yieldtrack::io
