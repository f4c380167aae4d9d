// FIT.json -> FitSpec, FitResult -> JSON (io/fit_json.h).
#include <cmath>

#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/reactor_log_csv.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

Json number_array(const std::vector<double>& values) {
  Json out = Json::array();
  for (double x : values) out.push_back(number_or_null(x));
  return out;
}

Json matrix_json(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(number_or_null(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

// {"t": [...], "D": [...], "y": [... | null]} given inline.
ReactorLog inline_log(ObjectReader& r) {
  ReactorLog log;
  log.source = "data";
  log.path = r.path();
  log.t = r.required_numbers("t");
  log.dilution = r.required_numbers("D");
  const Json& y = r.required("y");
  if (!y.is_array())
    throw InputError(r.child_path("y"), brief(y), "must be an array of numbers or null");
  for (std::size_t i = 0; i < y.size(); ++i)
    log.y.push_back(
        y[i].is_null() ? NAN : as_number(y[i], r.child_path("y") + "[" + std::to_string(i) + "]"));
  return log;
}

ReactorLog file_log(const std::string& name, const fs::path& base_dir, const std::string& path) {
  const fs::path file = fs::path(name).is_absolute() ? fs::path(name) : base_dir / name;
  return read_reactor_log_csv(file, name, path);
}

Experiment experiment(const Json& json, const fs::path& base_dir, const std::string& path,
                      const Json* shared_profile) {
  Experiment e;
  const Json* profile = shared_profile;
  std::string profile_path = "initial_profile";
  if (json.is_string()) {
    e.log = file_log(json.get<std::string>(), base_dir, path);
  } else if (json.is_object()) {
    ObjectReader r(json, path);
    if (r.has("path"))
      e.log = file_log(r.required_string("path"), base_dir, r.child_path("path"));
    else
      e.log = inline_log(r);
    if (const Json* own = r.optional("initial_profile")) {
      profile = own;
      profile_path = r.child_path("initial_profile");
    }
    r.finish();
  } else {
    throw InputError(path, brief(json),
                     "must be a CSV file name, {\"path\": ..., \"initial_profile\": ...} or "
                     "{\"t\": [...], \"D\": [...], \"y\": [...]}");
  }
  if (!profile)
    throw InputError(path + ".initial_profile", "",
                     "is required (here or at the top): the culture's age profile at the log's "
                     "first row");
  e.initial_profile = parse_profile(*profile, profile_path);
  return e;
}

std::vector<Experiment> experiments(const Json& data, const fs::path& base_dir,
                                    const Json* shared_profile) {
  std::vector<Experiment> out;
  if (!data.is_array()) {
    out.push_back(experiment(data, base_dir, "data", shared_profile));
    return out;
  }
  if (data.empty()) throw InputError("data", "[]", "needs at least one reactor log");
  for (std::size_t i = 0; i < data.size(); ++i)
    out.push_back(experiment(data[i], base_dir, "data[" + std::to_string(i) + "]", shared_profile));
  return out;
}

void parse_options(ObjectReader& r, FitOptions& o) {
  o.starts = r.optional_int("starts", o.starts);
  const int seed = r.optional_int("seed", 1);
  if (seed < 0) throw InputError(r.child_path("seed"), std::to_string(seed), "must be >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  o.profiles = r.optional_bool("profiles", o.profiles);
  o.max_iterations = r.optional_int("max_iterations", o.max_iterations);
  o.samples = r.optional_int("samples", o.samples);
  if (const Json* loss = r.optional("loss")) {
    ObjectReader l(*loss, r.child_path("loss"));
    o.loss.type = l.required_string("type");
    o.loss.scale = l.optional_number("scale", o.loss.scale);
    l.finish();
  }
  if (const Json* plant = r.optional("plant")) {
    ObjectReader p(*plant, r.child_path("plant"));
    if (p.has("steps_per_age"))
      o.plant.steps_per_unit_age =
          require_positive(p.required_number("steps_per_age"), p.child_path("steps_per_age"));
    o.plant.degree = p.optional_int("degree", o.plant.degree);
    p.finish();
  }
}

NoiseModel noise_of(const std::string& name, const std::string& path) {
  if (name == "relative") return NoiseModel::kRelative;
  if (name == "absolute") return NoiseModel::kAbsolute;
  throw InputError(path, "\"" + name + "\"", "must be \"relative\" or \"absolute\"");
}

Json estimate_json(const ParameterEstimate& e) {
  Json out{{"value", e.value},
           {"standard_error", number_or_null(e.standard_error)},
           {"interval_95", {number_or_null(e.interval_low), number_or_null(e.interval_high)}}};
  if (e.profiled)
    out["profile_interval_95"] = {e.profile_low ? Json(*e.profile_low) : Json(nullptr),
                                  e.profile_high ? Json(*e.profile_high) : Json(nullptr)};
  else
    out["profile_interval_95"] = nullptr;
  out["at_bound"] = e.at_bound;
  return out;
}

Json values_json(const std::vector<std::string>& names, const Eigen::VectorXd& x) {
  Json out = Json::object();
  for (std::size_t j = 0; j < names.size(); ++j) out[names[j]] = number_or_null(x[j]);
  return out;
}

Json experiment_json(const ExperimentFit& x) {
  Json used = Json::array();
  for (bool u : x.used) used.push_back(u);
  return {{"source", x.source},
          {"t", number_array(x.t)},
          {"D", number_array(x.dilution)},
          {"y", number_array(x.y)},
          {"fitted", number_array(x.fitted)},
          {"residuals", number_array(x.residuals)},
          {"used", used},
          {"curve",
           {{"t", number_array(x.curve_t)},
            {"y", number_array(x.curve_y)},
            {"low", number_array(x.curve_low)},
            {"high", number_array(x.curve_high)}}}};
}

}  // namespace

Json model_object(const Json& json, const fs::path& base_dir, const std::string& path) {
  if (json.is_object()) return json;
  if (!json.is_string())
    throw InputError(path, brief(json), "must be a model file name or an inline model object");
  fs::path file = json.get<std::string>();
  if (file.is_relative()) file = base_dir / file;
  try {
    return read_json_file(file);
  } catch (const InputError& error) {
    throw InputError(path, "\"" + file.string() + "\"", error.rule());
  }
}

ProfileSpec parse_profile(const Json& json, const std::string& path) {
  ProfileSpec x0;
  x0.field = path;
  if (!json.is_object()) {
    x0.function = parse_function_spec(json, path);
    return x0;
  }
  ObjectReader r(json, path);
  if (const Json* level = r.optional("equilibrium")) {
    if (level->is_string())
      x0.equilibrium_name = level->get<std::string>();
    else
      x0.equilibrium_level = require_positive(as_number(*level, r.child_path("equilibrium")),
                                              r.child_path("equilibrium"));
  } else if (r.has("formula")) {
    x0.function = parse_function_spec(r.required("formula"), r.child_path("formula"));
  } else if (r.has("a")) {
    x0.function = FunctionSpec{"", r.required_numbers("a"), r.required_numbers("value"), path};
  } else {
    throw InputError(path, brief(json),
                     "must be a formula string, {\"a\": [...], \"value\": [...]}, "
                     "{\"formula\": ...} or {\"equilibrium\": y0 or a name}");
  }
  x0.make_compatible = r.optional_bool("make_compatible", false);
  r.finish();
  return x0;
}

std::vector<EstimatedConstant> parse_estimates(const Json& json, const std::string& path) {
  if (!json.is_object() || json.empty())
    throw InputError(
        path, brief(json),
        "must name at least one constant: {\"k0\": {\"initial\": 5, \"bounds\": [2, 20]}}");
  std::vector<EstimatedConstant> out;
  for (auto it = json.begin(); it != json.end(); ++it) {
    ObjectReader r(it.value(), path + "." + it.key());
    EstimatedConstant e;
    e.name = it.key();
    e.field = r.path();
    e.initial = r.required_number("initial");
    const std::vector<double> bounds = r.required_numbers("bounds");
    if (bounds.size() != 2)
      throw InputError(r.child_path("bounds"), std::to_string(bounds.size()) + " numbers",
                       "must be [lower, upper]");
    e.lower = bounds[0];
    e.upper = bounds[1];
    r.finish();
    out.push_back(e);
  }
  return out;
}

FitDocument parse_fit(const Json& json, const fs::path& base_dir) {
  ObjectReader r(json, "");
  FitDocument doc;
  doc.model = model_object(r.required("model"), base_dir, "model");
  doc.spec.model = parse_model_spec(doc.model, "model");
  const Json* shared_profile = r.optional("initial_profile");
  doc.spec.experiments = experiments(r.required("data"), base_dir, shared_profile);
  doc.spec.estimate = parse_estimates(r.required("estimate"), "estimate");
  if (const Json* c = r.optional("constants"))
    doc.spec.profile_constants = parse_constants(*c, "constants");
  doc.spec.noise = noise_of(r.optional_string("noise", "relative"), "noise");
  parse_options(r, doc.spec.options);
  r.finish();
  validate_fit_spec(doc.spec);
  return doc;
}

FitDocument load_fit_file(const fs::path& file) {
  return parse_fit(read_json_file(file), file.parent_path());
}

Json fitted_model_json(const Json& model, const FitResult& result) {
  Json out = model;
  for (const auto& [name, value] : result.fitted_constants) out["constants"][name] = value;
  return out;
}

Json fit_result_json(const FitResult& r, const FitDocument& doc) {
  Json estimates = Json::object(), profiles = Json::object();
  for (const ParameterEstimate& e : r.estimates) {
    estimates[e.name] = estimate_json(e);
    if (!e.profiled) continue;
    std::vector<double> values, delta;
    for (const ProfilePoint& p : e.profile) values.push_back(p.value), delta.push_back(p.delta);
    profiles[e.name] = {{"values", number_array(values)}, {"delta", number_array(delta)}};
  }
  Json starts = Json::array();
  for (const SearchStart& s : r.starts)
    starts.push_back({{"initial", values_json(r.parameters, s.initial)},
                      {"estimate", values_json(r.parameters, s.estimate)},
                      {"residual_sd", number_or_null(s.residual_sd)},
                      {"iterations", s.iterations},
                      {"converged", s.converged},
                      {"usable", s.usable}});
  Json experiments = Json::array();
  for (const ExperimentFit& x : r.experiments) experiments.push_back(experiment_json(x));
  Json profile_constants = Json::object();
  for (const auto& [name, value] : r.profile_constants) profile_constants[name] = value;
  return {{"parameters", r.parameters},
          {"estimates", estimates},
          {"covariance", matrix_json(r.covariance)},
          {"correlation", matrix_json(r.correlation)},
          {"covariance_rank", r.covariance_rank},
          {"converged", r.converged},
          {"iterations", r.iterations},
          {"samples", r.samples},
          {"residual_sd", number_or_null(r.residual_sd)},
          {"t_quantile", number_or_null(r.t_quantile)},
          {"noise", noise_name(r.noise)},
          {"equilibrium_dilution",
           {{"value", number_or_null(r.equilibrium_dilution)},
            {"standard_error", number_or_null(r.equilibrium_dilution_se)}}},
          {"warnings", r.warnings},
          {"notes", r.notes},
          {"starts", starts},
          {"best_start", r.best_start},
          {"profiles",
           {{"threshold", number_or_null(r.t_quantile * r.t_quantile)}, {"parameters", profiles}}},
          {"experiments", experiments},
          {"profile_constants", profile_constants},
          {"fitted_model", fitted_model_json(doc.model, r)}};
}

}  // namespace yieldtrack::io
