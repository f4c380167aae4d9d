#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/pipeline_json.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

ControllerOptions parse_controller(const Json& json, const std::string& path) {
  ObjectReader r(json, path);
  ControllerOptions c;
  c.gains.gamma = r.optional_number("gamma", c.gains.gamma);
  c.gains.l1 = r.optional_number("l1", c.gains.l1);
  c.gains.l2 = r.optional_number("l2", c.gains.l2);
  if (const Json* z0 = r.optional("observer_initial")) {
    const std::vector<double> v = as_numbers(*z0, r.child_path("observer_initial"));
    if (v.size() != 2) {
      throw InputError(r.child_path("observer_initial"), brief(*z0),
                       "must be [z1, z2] (z2 is the initial guess of D*)");
    }
    c.observer_initial = {v[0], v[1]};
  }
  c.sample_period = r.optional_number("sample_period", c.sample_period);
  r.finish();
  validate_controller(c);
  return c;
}

ClosedLoopOptions parse_simulation(const Json& json, const std::string& path) {
  ObjectReader r(json, path);
  ClosedLoopOptions s;
  s.horizon = r.optional_number("horizon", s.horizon);
  s.output_step = r.optional_number("output_step", s.output_step);
  s.tolerance = r.optional_number("tolerance", s.tolerance);
  r.finish();
  validate_closed_loop(s);  // its errors name "simulation.<key>"
  return s;
}

GalerkinOptions parse_galerkin(const Json& json, const std::string& path) {
  ObjectReader r(json, path);
  GalerkinOptions g;
  g.basis = r.optional_string("basis", g.basis);
  if (g.basis != "paper" && g.basis != "modal") {
    throw InputError(r.child_path("basis"), g.basis, "must be \"paper\" or \"modal\"");
  }
  g.pairs = r.optional_int("pairs", g.pairs);
  if (g.pairs < 0) throw InputError(r.child_path("pairs"), std::to_string(g.pairs), "must be >= 0");
  r.finish();
  return g;
}

CertificateOptions parse_certificate(const Json& json, const std::string& path) {
  ObjectReader r(json, path);
  CertificateOptions c;
  c.target_fraction = r.optional_number("target_fraction", c.target_fraction);
  if (!(c.target_fraction > 0.0 && c.target_fraction < 1.0)) {
    throw InputError(r.child_path("target_fraction"), format_number(c.target_fraction),
                     "must be in (0, 1)");
  }
  r.finish();
  return c;
}

std::vector<std::string> parse_plants(const Json& json, const std::string& path) {
  if (!json.is_array() || json.empty()) {
    throw InputError(path, brief(json), "must be a non-empty list of plant names");
  }
  std::vector<std::string> plants;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const std::string name = as_string(json[i], p);
    if (name != "galerkin" && name != "characteristics") {
      throw InputError(p, name, "must be \"galerkin\" or \"characteristics\"");
    }
    plants.push_back(name);
  }
  return plants;
}

AgeFunction parse_initial_profile(const Json& json, const Constants& constants) {
  FunctionSpec spec = parse_function_spec(json, "initial_profile");
  return make_function(spec, constants, "a");
}

}  // namespace

PipelineSpec parse_pipeline(const Json& json, const fs::path& base_dir, const std::string& source) {
  ObjectReader r(json, "");
  PipelineSpec spec;
  spec.source = source;
  const Json& plan = r.required("plan");
  if (plan.is_string()) {
    const fs::path file = base_dir / as_string(plan, "plan");
    if (!fs::exists(file)) throw InputError("plan", plan.get<std::string>(), "plan file not found");
    spec.plan = load_plan_file(file);
  } else {
    spec.plan = parse_plan(plan, base_dir, "plan");
  }
  if (const Json* x0 = r.optional("initial_profile")) {
    spec.initial_profile = parse_initial_profile(*x0, spec.plan.model.constants);
  } else {
    spec.initial_profile = AgeFunction::constant(1.0);
  }
  spec.project_initial_profile = r.optional_bool("project_initial_profile", false);
  if (const Json* c = r.optional("controller"))
    spec.controller = parse_controller(*c, "controller");
  if (const Json* s = r.optional("simulation"))
    spec.simulation = parse_simulation(*s, "simulation");
  if (const Json* p = r.optional("plants")) spec.plants = parse_plants(*p, "plants");
  if (const Json* g = r.optional("galerkin")) spec.galerkin = parse_galerkin(*g, "galerkin");
  if (const Json* c = r.optional("certificate")) {
    spec.certificate = parse_certificate(*c, "certificate");
  }
  r.finish();
  return spec;
}

PipelineSpec load_pipeline_file(const fs::path& file) {
  return parse_pipeline(read_json_file(file), file.parent_path(), file.string());
}

}  // namespace yieldtrack::io
