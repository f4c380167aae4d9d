#include <yieldtrack/io/loop_json.h>
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/io/table_reference.h>
#include <yieldtrack/io/uncertainty_json.h>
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
  std::string dy = r.optional_string("derivative", "");  // empty: computed from y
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

}  // namespace

ReferencePtr parse_reference(const Json& json, const std::filesystem::path& base_dir,
                             const std::string& path) {
  // A planned reference inline: the JSON plan-reference writes, read as from a file.
  if (json.is_object() && json.value("type", Json()) == "bspline_log")
    return parse_bspline_reference(json, path);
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
    } else if (type == "table") {
      ref = parse_table_reference(r, base_dir);
    } else {
      throw InputError(r.child_path("type"), type,
                       "unknown reference type; use constant, ramp, paper_periodic, "
                       "polynomial_transition, formula, file, table or bspline_log (a "
                       "planned reference inline)");
    }
    return 0;
  });
  r.finish();
  return ref;
}

Scenario parse_scenario(const Json& json, const std::filesystem::path& base_dir) {
  return parse_scenario(json, base_dir, KnownScenarioBlocks{});
}

Scenario parse_scenario(const Json& json, const std::filesystem::path& base_dir,
                        const KnownScenarioBlocks& known) {
  ObjectReader r(json, "");
  Scenario s;
  const Scenario* k = known.scenario;
  const Json& model = r.required("model");
  const Json* plant_model = r.optional("plant_model");
  if (k && known.models) {
    s.model = k->model;
    s.plant_model = k->plant_model;
  } else {
    s.model = load_model(model, base_dir, "model");
    if (plant_model) {
      s.plant_model = load_model(*plant_model, base_dir, "plant_model");
      check_same_units(s.model.units, s.plant_model->units, "plant_model");
    }
  }
  const Json& initial_profile = r.required("initial_profile");
  s.initial_profile =
      k && known.models && known.initial_profile
          ? k->initial_profile
          : parse_initial_profile(initial_profile, s.simulated_model(), "initial_profile");
  const Json& reference = r.required("reference");
  s.reference =
      k && known.reference ? k->reference : parse_reference(reference, base_dir, "reference");
  if (const Json* c = r.optional("controller"))
    s.controller = parse_loop_controller(*c, s.model.constants);
  SimulationBlock simulation = parse_simulation(r.required("simulation"), "simulation", true);
  s.simulation = simulation.run;
  s.plant = simulation.plant;
  s.metrics = simulation.metrics;
  if (const Json* m = r.optional("measurement")) parse_measurement(*m, s.simulation, s.controller);
  if (const Json* a = r.optional("actuator")) s.simulation.actuator = parse_actuator(*a);
  if (const Json* p = r.optional("production"))
    s.simulation.production = parse_production(*p, s.model.constants);
  s.allow_invalid_reference = r.optional_bool("allow_invalid_reference", false);
  if (const Json* u = r.optional("uncertainty")) {
    s.uncertainty = parse_uncertainty(*u, base_dir, "uncertainty");
    validate(*s.uncertainty, s.simulated_model());
  }
  r.finish();
  return s;
}

Scenario load_scenario_file(const std::filesystem::path& file) {
  return parse_scenario(read_json_file(file), file.parent_path());
}

}  // namespace yieldtrack::io
