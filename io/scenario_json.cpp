#include <yieldtrack/io/loop_json.h>
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/references.h>

namespace yieldtrack::io {
namespace {

// Runs `make`, prefixing the field of an InputError with `path`.
template <class F>
auto within(const std::string& path, F&& make) {
  try {
    return make();
  } catch (const InputError& e) {
    if (e.field().rfind(path, 0) == 0) throw;
    throw e.within(path);
  }
}

ReferenceTail parse_tail(ObjectReader& r) {
  std::string kind = r.optional_string("tail", "unbounded");
  double time = r.optional_number("tail_time", 0.0);
  if (kind == "unbounded") return {ReferenceTail::Kind::kUnbounded, time};
  if (kind == "constant_after") return {ReferenceTail::Kind::kConstantAfter, time};
  if (kind == "periodic") {
    require_positive(time, r.child_path("tail_time"));
    return {ReferenceTail::Kind::kPeriodic, time};
  }
  throw InputError(r.child_path("tail"), kind,
                   "must be \"unbounded\", \"constant_after\" or \"periodic\"");
}

ReferencePtr parse_formula_reference(ObjectReader& r) {
  std::string y = r.required_string("y");
  std::string dy = r.required_string("derivative");
  Constants constants;
  if (const Json* c = r.optional("constants")) {
    ObjectReader cr(*c, r.child_path("constants"));
    for (auto it = c->begin(); it != c->end(); ++it) {
      constants[it.key()] = cr.required_number(it.key());
    }
    cr.finish();
  }
  return make_formula_reference(y, dy, constants, parse_tail(r), r.path());
}

InitialProfileSpec parse_initial_profile(const Json& json, const Constants& constants) {
  const std::string path = "initial_profile";
  InitialProfileSpec spec;
  if (json.is_string()) {
    spec.function = make_function({json.get<std::string>(), {}, {}, path}, constants);
    return spec;
  }
  ObjectReader r(json, path);
  if (r.has("equilibrium")) {
    spec.equilibrium_output =
        require_positive(r.required_number("equilibrium"), r.child_path("equilibrium"));
  } else if (r.has("formula")) {
    spec.function =
        make_function({r.required_string("formula"), {}, {}, r.child_path("formula")}, constants);
  } else if (r.has("a")) {
    FunctionSpec f{"", r.required_numbers("a"), r.required_numbers("value"), path};
    spec.function = make_function(f, constants);
  } else {
    throw InputError(path, brief(json),
                     "must be a formula string, {\"a\": [...], \"value\": [...]}, "
                     "{\"formula\": ...} or {\"equilibrium\": y0}");
  }
  spec.make_compatible = r.optional_bool("make_compatible", false);
  r.finish();
  return spec;
}

ControllerOptions parse_controller(const Json& json, const Constants& constants) {
  ObjectReader r(json, "controller");
  ControllerOptions c;
  const std::string type = r.optional_string("type", "feedback");
  if (type == "open_loop") {
    c.open_loop =
        parse_open_loop_dilution(r.required("dilution"), r.child_path("dilution"), constants);
  } else if (type != "feedback") {
    throw InputError(r.child_path("type"), type, "must be \"feedback\" or \"open_loop\"");
  }
  c.gains.gamma = r.optional_number("gamma", c.gains.gamma);
  if (const Json* l = r.optional("observer_gains")) {
    std::vector<double> v = as_numbers(*l, r.child_path("observer_gains"));
    if (v.size() != 2) {
      throw InputError(r.child_path("observer_gains"), brief(*l), "must be [l1, l2]");
    }
    c.gains.l1 = v[0];
    c.gains.l2 = v[1];
  }
  if (const Json* z = r.optional("observer_initial")) {
    std::vector<double> v = as_numbers(*z, r.child_path("observer_initial"));
    if (v.size() != 2) {
      throw InputError(r.child_path("observer_initial"), brief(*z), "must be [z1, z2]");
    }
    c.observer_initial = {v[0], v[1]};
  }
  c.sample_period = r.optional_number("sample_period", 0.0);
  r.finish();
  validate_controller(c);
  return c;
}

void parse_simulation(const Json& json, Scenario& s) {
  ObjectReader r(json, "simulation");
  s.plant.plant = r.optional_string("plant", s.plant.plant);
  if (s.plant.plant != "characteristics" && s.plant.plant != "galerkin" &&
      s.plant.plant != "upwind") {
    throw InputError(r.child_path("plant"), s.plant.plant,
                     "unknown plant; use \"characteristics\", \"galerkin\" or \"upwind\"");
  }
  s.simulation.horizon = r.required_number("horizon");
  s.simulation.output_step = r.optional_number("output_step", s.simulation.output_step);
  s.simulation.tolerance = r.optional_number("tolerance", s.simulation.tolerance);
  auto& ch = s.plant.characteristics;
  ch.steps_per_unit_age = r.optional_number("steps_per_age", ch.steps_per_unit_age);
  ch.degree = r.optional_int("degree", ch.degree);
  s.plant.galerkin.pairs = r.optional_int("pairs", s.plant.galerkin.pairs);
  s.plant.galerkin.basis = r.optional_string("basis", s.plant.galerkin.basis);
  if (s.plant.galerkin.basis != "paper" && s.plant.galerkin.basis != "modal") {
    throw InputError(r.child_path("basis"), s.plant.galerkin.basis,
                     "must be \"paper\" or \"modal\"");
  }
  if (s.plant.galerkin.pairs < 0) {
    throw InputError(r.child_path("pairs"), std::to_string(s.plant.galerkin.pairs), "must be >= 0");
  }
  s.plant.upwind.cells = r.optional_int("cells", s.plant.upwind.cells);
  s.plant.upwind.cfl = r.optional_number("cfl", s.plant.upwind.cfl);
  if (const Json* m = r.optional("metrics_after")) {
    s.metrics.max_after = as_numbers(*m, r.child_path("metrics_after"));
  }
  r.finish();
  validate_closed_loop(s.simulation);
}

}  // namespace

ReferencePtr parse_reference(const Json& json, const std::filesystem::path& base_dir,
                             const std::string& path) {
  ObjectReader r(json, path);
  std::string type = r.required_string("type");
  ReferencePtr ref;
  within(path, [&] {
    if (type == "constant") {
      ref = std::make_shared<ConstantReference>(r.required_number("value"));
    } else if (type == "ramp") {
      double offset = r.required_number("offset");
      ref = std::make_shared<RampReference>(offset, r.required_number("slope"));
    } else if (type == "paper_periodic") {
      double mean = r.required_number("mean"), amplitude = r.required_number("amplitude");
      ref = std::make_shared<PaperPeriodicReference>(mean, amplitude, r.required_number("omega"));
    } else if (type == "polynomial_transition") {
      double from = r.required_number("from"), to = r.required_number("to");
      ref =
          std::make_shared<PolynomialTransitionReference>(from, to, r.required_number("duration"));
    } else if (type == "formula") {
      ref = parse_formula_reference(r);
    } else if (type == "file") {
      std::filesystem::path file = r.required_string("path");
      ref = load_reference_file(file.is_absolute() ? file : base_dir / file);
    } else {
      throw InputError(r.child_path("type"), type,
                       "unknown reference type; use constant, ramp, paper_periodic, "
                       "polynomial_transition, formula or file");
    }
    return 0;
  });
  r.finish();
  return ref;
}

Scenario parse_scenario(const Json& json, const std::filesystem::path& base_dir) {
  ObjectReader r(json, "");
  Scenario s;
  s.model = load_model(r.required("model"), base_dir, "model");
  if (const Json* p = r.optional("plant_model"))
    s.plant_model = load_model(*p, base_dir, "plant_model");
  s.initial_profile =
      parse_initial_profile(r.required("initial_profile"), s.simulated_model().constants);
  s.reference = parse_reference(r.required("reference"), base_dir, "reference");
  if (const Json* c = r.optional("controller"))
    s.controller = parse_controller(*c, s.model.constants);
  parse_simulation(r.required("simulation"), s);
  if (const Json* m = r.optional("measurement")) parse_measurement(*m, s.simulation, s.controller);
  if (const Json* a = r.optional("actuator")) s.simulation.actuator = parse_actuator(*a);
  if (const Json* p = r.optional("production"))
    s.simulation.production = parse_production(*p, s.model.constants);
  s.allow_invalid_reference = r.optional_bool("allow_invalid_reference", false);
  r.finish();
  return s;
}

Scenario load_scenario_file(const std::filesystem::path& file) {
  return parse_scenario(read_json_file(file), file.parent_path());
}

}  // namespace yieldtrack::io
