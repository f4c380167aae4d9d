// The controller, initial-profile and simulation blocks (io/scenario_blocks.h).
#include <algorithm>

#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/scenario_blocks.h>

namespace yieldtrack::io {
namespace {

Eigen::Vector2d pair_of(const Json& json, const std::string& path, const std::string& rule) {
  const std::vector<double> v = as_numbers(json, path);
  if (v.size() != 2) throw InputError(path, brief(json), rule);
  return {v[0], v[1]};
}

// "observer_gains": [l1, l2] or "l1", "l2"; not both.
void parse_observer_gains(ObjectReader& r, ControllerGains& gains) {
  const bool separate = r.has("l1") || r.has("l2");
  if (const Json* l = r.optional("observer_gains")) {
    if (separate) {
      throw InputError(r.child_path("observer_gains"), brief(*l),
                       "give either \"observer_gains\" or \"l1\" and \"l2\", not both");
    }
    const Eigen::Vector2d v = pair_of(*l, r.child_path("observer_gains"), "must be [l1, l2]");
    gains.l1 = v[0];
    gains.l2 = v[1];
  }
  gains.l1 = r.optional_number("l1", gains.l1);
  gains.l2 = r.optional_number("l2", gains.l2);
}

AgeFunction profile_function(const FunctionSpec& spec, const AgeModel& model) {
  check_table_ages(spec, model.written_age_max());
  return make_function(spec, model.constants);
}

}  // namespace

const std::vector<std::string>& plant_names() {
  static const std::vector<std::string> names{"characteristics", "galerkin", "upwind"};
  return names;
}

const std::string& require_plant_name(const std::string& name, const std::string& field) {
  const auto& names = plant_names();
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) {
    throw InputError(field, "\"" + name + "\"",
                     "unknown plant; use \"characteristics\", \"galerkin\" or \"upwind\"");
  }
  return *found;
}

ControllerOptions parse_controller(const Json& json, const std::string& path) {
  ObjectReader r(json, path);
  ControllerOptions c;
  c.gains.gamma = r.optional_number("gamma", c.gains.gamma);
  parse_observer_gains(r, c.gains);
  if (const Json* z = r.optional("observer_initial")) {
    c.observer_initial = pair_of(*z, r.child_path("observer_initial"),
                                 "must be [z1, z2] (z2 is the initial guess of D*)");
  }
  c.sample_period = r.optional_number("sample_period", c.sample_period);
  r.finish();
  validate_controller(c);
  return c;
}

Json controller_to_json(const ControllerOptions& c) {
  return {{"gamma", c.gains.gamma},
          {"l1", c.gains.l1},
          {"l2", c.gains.l2},
          {"observer_initial", {c.observer_initial[0], c.observer_initial[1]}},
          {"sample_period", c.sample_period}};
}

InitialProfileSpec parse_initial_profile(const Json& json, const AgeModel& model,
                                         const std::string& path) {
  InitialProfileSpec spec;
  if (!json.is_object()) {  // a formula string or a number
    spec.function = profile_function(parse_function_spec(json, path), model);
    return spec;
  }
  ObjectReader r(json, path);
  if (r.has("equilibrium")) {
    spec.equilibrium_output =
        require_positive(r.required_number("equilibrium"), r.child_path("equilibrium"));
  } else if (r.has("formula")) {
    spec.function = profile_function(
        parse_function_spec(r.required("formula"), r.child_path("formula")), model);
  } else if (r.has("a")) {
    spec.function =
        profile_function({"", r.required_numbers("a"), r.required_numbers("value"), path}, model);
  } else {
    throw InputError(path, brief(json),
                     "must be a formula string, {\"a\": [...], \"value\": [...]}, "
                     "{\"formula\": ...} or {\"equilibrium\": y0}");
  }
  spec.make_compatible = r.optional_bool("make_compatible", false);
  r.finish();
  return spec;
}

void validate_galerkin(const GalerkinOptions& options, const std::string& path) {
  if (options.basis != "paper" && options.basis != "modal") {
    throw InputError(path + ".basis", "\"" + options.basis + "\"",
                     "must be \"paper\" or \"modal\"");
  }
  if (options.pairs < 0) {
    throw InputError(path + ".pairs", std::to_string(options.pairs), "must be >= 0");
  }
}

SimulationBlock parse_simulation(const Json& json, const std::string& path, bool horizon_required) {
  ObjectReader r(json, path);
  SimulationBlock b;
  b.plant_given = r.has("plant");
  if (b.plant_given) {
    b.plant.plant = require_plant_name(r.required_string("plant"), r.child_path("plant"));
  }
  b.run.horizon =
      horizon_required ? r.required_number("horizon") : r.optional_number("horizon", b.run.horizon);
  // Default output step horizon / 2000 (0.01 for the paper's horizon 20), in any time unit.
  b.run.output_step = r.optional_number("output_step", b.run.horizon / 2000);
  b.run.tolerance = r.optional_number("tolerance", b.run.tolerance);
  auto& ch = b.plant.characteristics;
  if (r.has("steps_per_age")) ch.steps_per_unit_age = r.required_number("steps_per_age");
  ch.degree = r.optional_int("degree", ch.degree);
  b.plant.galerkin.pairs = r.optional_int("pairs", b.plant.galerkin.pairs);
  b.plant.galerkin.basis = r.optional_string("basis", b.plant.galerkin.basis);
  validate_galerkin(b.plant.galerkin, path);
  b.plant.upwind.cells = r.optional_int("cells", b.plant.upwind.cells);
  b.plant.upwind.cfl = r.optional_number("cfl", b.plant.upwind.cfl);
  if (const Json* m = r.optional("metrics_after")) {
    b.metrics.max_after = as_numbers(*m, r.child_path("metrics_after"));
  }
  r.finish();
  validate_closed_loop(b.run);  // its errors name "simulation.<key>"
  return b;
}

}  // namespace yieldtrack::io
