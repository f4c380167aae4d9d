// EXPERIMENT.json -> DesignSpec, the plan CSV and the design's JSON (io/design_json.h).
#include <cmath>

#include <yieldtrack/io/design_json.h>
#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/reactor_log_csv.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

// A name with its nominal value and bounds nominal +- |nominal| (+-1 around 0).
EstimatedConstant nominal_estimate(const std::string& name, const DesignSpec& d,
                                   Constants& profile_constants, const std::string& path) {
  EstimatedConstant e;
  e.name = name;
  e.field = path;
  if (d.model.constants.count(name)) {
    e.initial = d.model.constants.at(name);
  } else if (profile_constants.count(name)) {
    e.initial = profile_constants.at(name);
    profile_constants.erase(name);  // estimated, not fixed
  } else {
    throw InputError(path, name,
                     "has no nominal value: it is neither a constant of the model nor one of "
                     "\"constants\"");
  }
  const double half = e.initial != 0 ? std::abs(e.initial) : 1.0;
  e.lower = e.initial - half;
  e.upper = e.initial + half;
  return e;
}

std::vector<EstimatedConstant> estimates_of(const Json& json, DesignSpec& d) {
  if (json.is_object()) return parse_estimates(json, "estimate");
  if (!json.is_array() || json.empty())
    throw InputError("estimate", brief(json),
                     "must be a list of names [\"k0\", ...] or an object as in FIT.json");
  std::vector<EstimatedConstant> out;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const std::string path = "estimate[" + std::to_string(i) + "]";
    out.push_back(nominal_estimate(as_string(json[i], path), d, d.profile_constants, path));
  }
  return out;
}

ReactorLog schedule_of(const Json& json, const fs::path& base_dir) {
  if (json.is_string()) {
    const std::string name = json.get<std::string>();
    const fs::path file = fs::path(name).is_absolute() ? fs::path(name) : base_dir / name;
    return read_reactor_log_csv(file, name, "dilution");
  }
  ObjectReader r(json, "dilution");
  ReactorLog log;
  log.path = "dilution";
  log.source = "dilution";
  log.t = r.required_numbers("t");
  log.dilution = r.required_numbers("D");
  r.finish();
  if (log.t.size() != log.dilution.size() || log.t.empty())
    throw InputError(
        "dilution.D", std::to_string(log.dilution.size()) + " values",
        "needs one value per time (" + std::to_string(log.t.size()) + "), at least one");
  log.y.assign(log.t.size(), NAN);
  return log;
}

void parse_dilution(const Json* json, DesignSpec& d, const fs::path& base_dir) {
  if (!json) return;
  if (json->is_number()) {
    d.dilution = as_number(*json, "dilution");
    return;
  }
  d.schedule = schedule_of(*json, base_dir);
}

}  // namespace

DesignSpec parse_design(const Json& json, const fs::path& base_dir) {
  ObjectReader r(json, "");
  DesignSpec d;
  d.model = parse_model_spec(model_object(r.required("model"), base_dir, "model"), "model");
  d.initial_profile = parse_profile(r.required("initial_profile"), "initial_profile");
  if (const Json* c = r.optional("constants"))
    d.profile_constants = parse_constants(*c, "constants");
  d.estimate = estimates_of(r.required("estimate"), d);
  d.duration = r.required_number("duration");
  r.required("samples");
  d.samples = r.optional_int("samples", 0);
  const std::string noise = r.optional_string("noise", "relative");
  if (noise != "relative" && noise != "absolute")
    throw InputError("noise", "\"" + noise + "\"", "must be \"relative\" or \"absolute\"");
  d.noise = noise == "relative" ? NoiseModel::kRelative : NoiseModel::kAbsolute;
  d.noise_level = r.required_number("noise_level");
  parse_dilution(r.optional("dilution"), d, base_dir);
  d.min_spacing = r.optional_number("min_spacing", 0.0);
  d.candidates = r.optional_int("candidates", 0);
  if (const Json* plant = r.optional("plant")) {
    ObjectReader p(*plant, "plant");
    if (p.has("steps_per_age"))
      d.plant.steps_per_unit_age =
          require_positive(p.required_number("steps_per_age"), p.child_path("steps_per_age"));
    d.plant.degree = p.optional_int("degree", d.plant.degree);
    p.finish();
  }
  r.finish();
  return d;
}

DesignSpec load_design_file(const fs::path& file) {
  return parse_design(read_json_file(file), file.parent_path());
}

std::string design_plan_csv(const DesignResult& r) {
  CsvColumn measure{"measure", {}};
  for (bool m : r.measure) measure.values.push_back(m ? 1 : 0);
  return reactor_log_csv(r.plan, {measure});
}

Json design_result_json(const DesignResult& r) {
  Json nominal = Json::object(), errors = Json::object();
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    nominal[r.parameters[j]] = r.nominal[j];
    errors[r.parameters[j]] = {{"d_optimal", number_or_null(r.standard_errors[j])},
                               {"equal_spacing", number_or_null(r.equal_standard_errors[j])}};
  }
  return {{"parameters", r.parameters},
          {"nominal", nominal},
          {"times", r.times},
          {"equal_times", r.equal_times},
          {"standard_errors", errors},
          {"log_det", number_or_null(r.log_det)},
          {"equal_log_det", number_or_null(r.equal_log_det)},
          {"equilibrium_dilution", number_or_null(r.equilibrium_dilution)},
          {"exchanges", r.exchanges}};
}

}  // namespace yieldtrack::io
