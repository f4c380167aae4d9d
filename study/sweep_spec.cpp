// The sweep JSON reader (include/yieldtrack/study/sweep_spec.h).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/json_path.h>
#include <yieldtrack/study/sweep_spec.h>

namespace yieldtrack::study {

namespace {

namespace fs = std::filesystem;

std::string quoted(const Json& value) { return io::brief(value); }

std::pair<double, double> number_pair(const Json& json, const std::string& field) {
  const std::vector<double> pair = io::as_numbers(json, field);
  if (pair.size() != 2) throw InputError(field, quoted(json), "must be a pair of numbers [a, b]");
  for (double v : pair)
    if (!std::isfinite(v)) throw InputError(field, quoted(json), "must be finite numbers");
  return {pair[0], pair[1]};
}

long positive_integer(const Json& json, const std::string& field) {
  const double value = io::as_number(json, field);
  if (!(value >= 1) || value != std::floor(value) || value > 1e12)
    throw InputError(field, quoted(json), "must be a positive integer");
  return static_cast<long>(value);
}

void read_range(io::ObjectReader& r, Parameter& p, const std::string& field) {
  const auto [lo, hi] = number_pair(r.required("range"), field + ".range");
  if (!(lo < hi))
    throw InputError(field + ".range", quoted(r.required("range")),
                     "an empty range: needs lo < hi");
  const long count = positive_integer(r.required("count"), field + ".count");
  if (count < 2)
    throw InputError(field + ".count", std::to_string(count),
                     "a range needs at least 2 points (use \"values\" for one)");
  const bool log = r.optional_bool("log", false);
  if (log && !(lo > 0))
    throw InputError(field + ".range", quoted(r.required("range")), "a log range needs lo > 0");
  p.kind = Parameter::Kind::kRange;
  for (long i = 0; i < count; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(count - 1);
    double v = log ? lo * std::pow(hi / lo, s) : lo + (hi - lo) * s;
    if (i == count - 1) v = hi;
    p.values.emplace_back(v);
  }
}

void read_distribution(io::ObjectReader& r, Parameter& p, const std::string& field,
                       const std::string& name) {
  const auto [a, b] = number_pair(r.required(name), field + "." + name);
  const Json& given = r.required(name);
  if (name == "uniform") {
    if (!(a < b)) throw InputError(field + ".uniform", quoted(given), "needs lo < hi");
    p.kind = Parameter::Kind::kUniform;
  } else if (name == "normal") {
    if (!(b > 0))
      throw InputError(field + ".normal", quoted(given), "needs a standard deviation sd > 0");
    p.kind = Parameter::Kind::kNormal;
  } else {
    if (!(b > 0)) throw InputError(field + ".lognormal", quoted(given), "needs sigma > 0");
    p.kind = Parameter::Kind::kLognormal;
  }
  p.first = a;
  p.second = b;
}

Parameter read_parameter(const Json& json, const std::string& field) {
  if (!json.is_object())
    throw InputError(field, quoted(json),
                     "must be an object {\"path\": ..., and one of values, range, uniform, "
                     "normal, lognormal}");
  io::ObjectReader r(json, field);
  Parameter p;
  p.path = r.required_string("path");
  int given = 0;
  for (const char* key : {"values", "range", "uniform", "normal", "lognormal"}) given += r.has(key);
  if (given != 1)
    throw InputError(field, quoted(json),
                     "needs exactly one of \"values\", \"range\" (with \"count\"), \"uniform\", "
                     "\"normal\", \"lognormal\"");
  if (const Json* values = r.optional("values")) {
    if (!values->is_array() || values->empty())
      throw InputError(field + ".values", quoted(*values), "must be a non-empty array");
    p.values.assign(values->begin(), values->end());
  } else if (r.has("range")) {
    read_range(r, p, field);
  } else {
    for (const char* name : {"uniform", "normal", "lognormal"})
      if (r.has(name)) read_distribution(r, p, field, name);
  }
  r.finish();
  return p;
}

Design read_design(const std::string& name) {
  if (name == "grid") return Design::kGrid;
  if (name == "monte_carlo") return Design::kMonteCarlo;
  if (name == "latin_hypercube") return Design::kLatinHypercube;
  throw InputError("design", "\"" + name + "\"",
                   "must be \"grid\", \"monte_carlo\" or \"latin_hypercube\"");
}

// The base: inline, or a file (then its folder resolves its relative paths).
Json read_base(const Json& base, const fs::path& base_dir, fs::path& resolved_dir) {
  resolved_dir = base_dir;
  if (base.is_object()) return base;
  if (!base.is_string())
    throw InputError("base", quoted(base), "must be a scenario or pipeline object or a file name");
  const fs::path file = base_dir / base.get<std::string>();
  resolved_dir = file.parent_path();
  return io::read_json_file(file);
}

// Reads a case (or the base) as its command does; InputError when it cannot.
void read_case(const SweepSpec& spec, const Json& json) {
  if (spec.fit)
    io::parse_fit(json, spec.base_dir);
  else if (spec.pipeline)
    io::parse_pipeline(json, spec.base_dir, "sweep base");
  else
    io::parse_scenario(json, spec.base_dir);
}

// The base with `value` at the parameter's path must still be readable; an
// error at that path means the path or the value does not fit the base.
void check_substitution(const SweepSpec& spec, const Parameter& p, const Json& value,
                        const std::string& field) {
  Json trial = spec.base;
  set_at(trial, parse_json_path(p.path, field + ".path"), value, p.path, field + ".path");
  try {
    read_case(spec, trial);
  } catch (const InputError& e) {
    const std::string& at = e.field();
    const bool here = at == p.path || at.ends_with("." + p.path) ||
                      (at.starts_with(p.path) && at.size() > p.path.size() &&
                       (at[p.path.size()] == '.' || at[p.path.size()] == '['));
    if (here) throw InputError(field, p.path + " = " + quoted(value), e.rule());
  }
}

// A typical value of a distribution: its median.
double median(const Parameter& p) {
  switch (p.kind) {
    case Parameter::Kind::kUniform:
      return 0.5 * (p.first + p.second);
    case Parameter::Kind::kLognormal:
      return std::exp(p.first);
    default:
      return p.first;
  }
}

// Every listed value must have the JSON type of the value it replaces.
void check_value_types(const SweepSpec& spec, const Parameter& p, const std::string& field) {
  const Json* existing = find_at(spec.base, parse_json_path(p.path, field + ".path"));
  const Json sample = p.is_distribution() ? Json(median(p)) : p.values.front();
  for (std::size_t i = 0; existing && i < p.values.size(); ++i) {
    const bool numbers = existing->is_number() && p.values[i].is_number();
    if (!numbers && existing->type() != p.values[i].type())
      throw InputError(
          field + ".values[" + std::to_string(i) + "]", quoted(p.values[i]),
          "has the wrong type for " + p.path + " (the base holds " + quoted(*existing) + ")");
  }
  if (existing && p.is_distribution() && !existing->is_number())
    throw InputError(field, p.path,
                     "a distribution gives numbers, but the base holds " + quoted(*existing));
  check_substitution(spec, p, sample, field);
}

// Every string of `json`, and of the JSON files its strings name (relative
// to `dir`), followed once each: where a formula can use a constant.
void collect_strings(const Json& json, const fs::path& dir, std::vector<std::string>& out,
                     std::vector<fs::path>& seen) {
  if (json.is_structured()) {
    for (const Json& item : json) collect_strings(item, dir, out, seen);
    return;
  }
  if (!json.is_string()) return;
  const std::string& text = json.get_ref<const std::string&>();
  out.push_back(text);
  std::error_code ec;
  const fs::path file = dir / text;
  if (text.size() > 4096 || !text.ends_with(".json") || !fs::is_regular_file(file, ec)) return;
  if (std::find(seen.begin(), seen.end(), fs::weakly_canonical(file, ec)) != seen.end()) return;
  seen.push_back(fs::weakly_canonical(file, ec));
  collect_strings(io::read_json_file(file), file.parent_path(), out, seen);
}

// Whether `name` appears as an identifier (not part of a longer one) in `text`.
bool names_identifier(const std::string& text, const std::string& name) {
  const auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool starts = at == 0 || !part(text[at - 1]);
    const bool ends = at + name.size() == text.size() || !part(text[at + name.size()]);
    if (starts && ends) return true;
  }
  return false;
}

// A varied model constant must be able to change the case: one that the
// model's calibrate block solves for is overwritten, and one that no formula
// of the case names (model, plant model, initial profile, reference,
// schedule) is never read.
void check_varies_something(const SweepSpec& spec, const Parameter& p, const std::string& field) {
  const std::vector<PathStep> steps = parse_json_path(p.path, field + ".path");
  if (steps.size() < 2 || !std::holds_alternative<std::string>(steps.back())) return;
  const auto* constants = std::get_if<std::string>(&steps[steps.size() - 2]);
  if (!constants || *constants != "constants") return;
  const std::string& name = std::get<std::string>(steps.back());
  const Json* model = find_at(spec.base, {steps.begin(), steps.end() - 2});
  if (model && model->is_object() && model->contains("calibrate") &&
      (*model)["calibrate"].is_object() && (*model)["calibrate"].value("constant", "") == name)
    throw InputError(field + ".path", p.path,
                     "is the constant the model's calibrate block solves for (so that D* = " +
                         quoted((*model)["calibrate"].value("equilibrium_dilution", Json())) +
                         "): every case would overwrite the varied value; vary the calibrated "
                         "D* (calibrate.equilibrium_dilution) or remove the calibrate block");
  std::vector<std::string> strings;
  std::vector<fs::path> seen;
  collect_strings(spec.base, spec.base_dir, strings, seen);
  if (std::none_of(strings.begin(), strings.end(),
                   [&](const std::string& text) { return names_identifier(text, name); }))
    throw InputError(field + ".path", p.path,
                     "no formula of the case uses the constant " + name +
                         " (model, plant model, initial profile, reference, schedule): varying "
                         "it changes nothing; check the name");
}

// The sample of the box's plants ("box_sample"), for a scenario base with a box only.
BoxSampleOptions read_box_sample(const Json& json, bool box) {
  if (!box)
    throw InputError("box_sample", quoted(json),
                     "the base is not a scenario with an \"uncertainty\" box: leave it out");
  io::ObjectReader r(json, "box_sample");
  BoxSampleOptions o;
  const double samples = r.optional_number("samples", o.samples);
  if (samples != std::floor(samples) || !(samples >= 0) || samples > 100000)
    throw InputError("box_sample.samples", quoted(json["samples"]),
                     "must be an integer in [0, 100000]");
  const double seed = r.optional_number("seed", o.seed);
  if (seed != std::floor(seed) || !(seed >= 0) || seed > 4294967295.0)
    throw InputError("box_sample.seed", quoted(json["seed"]),
                     "must be an integer in [0, 4294967295]");
  r.finish();
  o.samples = static_cast<int>(samples), o.seed = static_cast<unsigned>(seed);
  return o;
}

// A constant of the box in the model the box's plants come from cannot be
// varied: each plant of the box sets it, so the case's value would reach the
// nominal run only (and a value outside the box breaks the box).
void check_not_in_box(const SweepSpec& spec, const Uncertainty& box, const Parameter& p,
                      const std::string& field) {
  const std::vector<PathStep> steps = parse_json_path(p.path, field + ".path");
  if (steps.size() != 3) return;
  const auto* block = std::get_if<std::string>(&steps[0]);
  const auto* constants = std::get_if<std::string>(&steps[1]);
  const auto* name = std::get_if<std::string>(&steps[2]);
  const std::string simulated = spec.base.contains("plant_model") ? "plant_model" : "model";
  if (!block || !constants || !name || *block != simulated || *constants != "constants") return;
  const auto it = box.constants.find(*name);
  if (it == box.constants.end()) return;
  const std::string from = box.path + (box.source == "fit" ? ".fit" : ".constants." + *name);
  throw InputError(
      field + ".path", p.path,
      "is the constant " + *name + " of the base's uncertainty box (" + *name + " in [" +
          format_number(it->second.lo) + ", " + format_number(it->second.hi) + "] from " + from +
          "): every plant of the box sets it, so a case cannot; vary the box's "
          "interval instead (" +
          box.path + ".constants." + *name + "), or leave " + *name + " out of the box");
}

// The base alone must be readable; its errors name "base.<field>".
void check_base(const SweepSpec& spec) {
  try {
    read_case(spec, spec.base);
  } catch (const InputError& e) {
    throw InputError(e.field().empty() ? "base" : "base." + e.field(), e.value(), e.rule());
  }
}

void check_case_count(const SweepSpec& spec, long case_limit) {
  const long count = spec.case_count();
  if (count > case_limit)
    throw InputError(spec.design == Design::kGrid ? "vary" : "samples", std::to_string(count),
                     "more cases than the limit " + std::to_string(case_limit) +
                         " (raise it with --allow-many-cases)");
}

}  // namespace

long SweepSpec::case_count() const {
  if (design != Design::kGrid) return samples;
  long count = 1;
  for (const Parameter& p : vary) {
    count *= static_cast<long>(p.values.size());
    if (count > 1'000'000'000L) return count;
  }
  return count;
}

std::string design_name(Design design) {
  switch (design) {
    case Design::kGrid:
      return "grid";
    case Design::kMonteCarlo:
      return "monte_carlo";
    case Design::kLatinHypercube:
      return "latin_hypercube";
  }
  return "grid";
}

SweepSpec parse_sweep_spec(const Json& json, const fs::path& base_dir, long case_limit) {
  if (!json.is_object()) throw InputError("sweep", quoted(json), "must be a JSON object");
  io::ObjectReader r(json, "");
  SweepSpec spec;
  spec.base = read_base(r.required("base"), base_dir, spec.base_dir);
  if (!spec.base.is_object())
    throw InputError("base", quoted(spec.base), "must be a scenario or pipeline object");
  spec.fit = spec.base.contains("estimate") && spec.base.contains("data");
  spec.pipeline = !spec.fit && spec.base.contains("plan");
  spec.design = read_design(r.optional_string("design", "grid"));
  const Json& vary = r.required("vary");
  if (!vary.is_array() || vary.empty())
    throw InputError("vary", quoted(vary), "must be a non-empty array of parameters");
  for (std::size_t i = 0; i < vary.size(); ++i) {
    const std::string field = "vary[" + std::to_string(i) + "]";
    spec.vary.push_back(read_parameter(vary[i], field));
    inline_files_along(spec.base, parse_json_path(spec.vary.back().path, field + ".path"),
                       spec.base_dir);
    if (spec.design == Design::kGrid && spec.vary.back().is_distribution())
      throw InputError(field, spec.vary.back().path,
                       "a distribution needs \"design\": \"monte_carlo\" or \"latin_hypercube\"");
  }
  if (spec.design != Design::kGrid) {
    spec.samples = positive_integer(r.required("samples"), "samples");
    const double seed = r.optional_number("seed", 0);
    if (!(seed >= 0) || seed != std::floor(seed) || seed > 9.0e15)
      throw InputError("seed", io::brief(r.required("seed")), "must be a non-negative integer");
    spec.seed = static_cast<std::uint64_t>(seed);
  } else if (r.has("samples") || r.has("seed")) {
    throw InputError(r.has("samples") ? "samples" : "seed", "",
                     "only monte_carlo and latin_hypercube designs draw samples");
  }
  spec.certify = r.optional_bool("certify", false);
  if (spec.certify && spec.fit)
    throw InputError("certify", "true", "a fit has no certificate: leave \"certify\" out");
  spec.box = !spec.fit && !spec.pipeline && spec.base.contains("uncertainty");
  if (const Json* sample = r.optional("box_sample"))
    spec.box_sample = read_box_sample(*sample, spec.box);
  r.finish();
  check_case_count(spec, case_limit);
  check_base(spec);
  const std::optional<Uncertainty> box =
      spec.box ? io::parse_scenario(spec.base, spec.base_dir).uncertainty : std::nullopt;
  for (std::size_t i = 0; i < spec.vary.size(); ++i) {
    const std::string field = "vary[" + std::to_string(i) + "]";
    if (box) check_not_in_box(spec, *box, spec.vary[i], field);
    check_value_types(spec, spec.vary[i], field);
    check_varies_something(spec, spec.vary[i], field);
  }
  return spec;
}

SweepSpec load_sweep_file(const fs::path& file, long case_limit) {
  return parse_sweep_spec(io::read_json_file(file), file.parent_path(), case_limit);
}

}  // namespace yieldtrack::study
