#include <algorithm>

#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/pipeline_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/io/uncertainty_json.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

GalerkinOptions parse_galerkin(const Json& json, const std::string& path) {
  ObjectReader r(json, path);
  GalerkinOptions g;
  g.basis = r.optional_string("basis", g.basis);
  g.pairs = r.optional_int("pairs", g.pairs);
  r.finish();
  validate_galerkin(g, path);
  return g;
}

CertificateOptions parse_certificate(const Json& json, const std::string& path) {
  ObjectReader r(json, path);
  CertificateOptions c;
  c.target_fraction = r.optional_number("target_fraction", c.target_fraction);
  r.finish();
  try {
    validate(c);  // the library's rules
  } catch (const InputError& e) {
    throw e.within(path);
  }
  return c;
}

std::vector<std::string> parse_plants(const Json& json, const std::string& path) {
  if (!json.is_array() || json.empty()) {
    throw InputError(path, brief(json), "must be a non-empty list of plant names");
  }
  std::vector<std::string> plants;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const std::string& name = require_plant_name(as_string(json[i], p), p);
    if (std::find(plants.begin(), plants.end(), name) != plants.end()) {
      throw InputError(p, "\"" + name + "\"", "is listed twice; each plant runs once");
    }
    plants.push_back(name);
  }
  return plants;
}

PlanSpec parse_plan_entry(const Json& plan, const fs::path& base_dir, bool check_request) {
  if (!plan.is_string()) return parse_plan(plan, base_dir, "plan", check_request);
  const fs::path file = base_dir / as_string(plan, "plan");
  if (!fs::exists(file)) throw InputError("plan", brief(plan), "plan file not found");
  return load_plan_file(file);
}

// "initial_profile" and its alias "project_initial_profile". Without one, x0
// is the equilibrium profile at the start of a transition, from x* (it
// satisfies (BC) and A3); a periodic plan or "from": "initial" needs the key.
void parse_profile(ObjectReader& r, PipelineSpec& spec) {
  if (const Json* x0 = r.optional("initial_profile")) {
    spec.initial_profile = parse_initial_profile(*x0, spec.simulated_model(), "initial_profile");
  } else if (spec.plan.request.kind == PlanKind::kTransition && !spec.plan.from_initial) {
    spec.initial_profile.equilibrium_output = spec.plan.request.from;
  } else {
    throw InputError("initial_profile", "",
                     "is required for a periodic plan or \"from\": \"initial\" (the default, "
                     "the equilibrium profile from x* at the start of a transition, needs a "
                     "numeric \"from\")");
  }
  if (const Json* project = r.optional("project_initial_profile")) {
    const Json* x0 = r.optional("initial_profile");
    if (x0 && x0->is_object() && x0->contains("make_compatible")) {
      throw InputError("project_initial_profile", brief(*project),
                       "give either project_initial_profile or "
                       "initial_profile.make_compatible, not both");
    }
    spec.initial_profile.make_compatible =
        r.optional_bool("project_initial_profile", false) || spec.initial_profile.make_compatible;
  }
}

// "simulation", "plants" and the alias "galerkin".
void parse_plants_and_simulation(ObjectReader& r, PipelineSpec& spec) {
  const Json* simulation = r.optional("simulation");
  SimulationBlock block;
  if (simulation) block = parse_simulation(*simulation, "simulation", false);
  spec.simulation = block.run;
  spec.plant_options = block.plant;
  spec.metrics = block.metrics;
  if (const Json* p = r.optional("plants")) {
    if (block.plant_given) {
      throw InputError("simulation.plant", brief(simulation->at("plant")),
                       "give either \"plants\" or simulation.plant, not both");
    }
    spec.plants = parse_plants(*p, "plants");
  } else if (block.plant_given) {
    spec.plants = {block.plant.plant};
  }
  if (const Json* g = r.optional("galerkin")) {
    if (simulation && (simulation->contains("basis") || simulation->contains("pairs"))) {
      throw InputError("galerkin", brief(*g),
                       "give either \"galerkin\" or simulation.basis/pairs, not both");
    }
    spec.plant_options.galerkin = parse_galerkin(*g, "galerkin");
  }
}

// "uncertainty": the box of the whole pipeline, in place of the plan's: the
// plan is planned over it, and its plants are certified and run.
void parse_box(const Json& json, const fs::path& base_dir, PipelineSpec& spec) {
  if (spec.plan.request.equilibrium_interval) {
    throw InputError("uncertainty", brief(json),
                     "the plan gives equilibrium_interval, which the box determines (the proven "
                     "D* range over it); give one of them");
  }
  Uncertainty box = parse_uncertainty(json, base_dir, "uncertainty");
  validate(box, spec.plan.model);
  if (spec.plant_model) validate(box, *spec.plant_model);
  spec.plan.uncertainty = std::move(box);
}

}  // namespace

PipelineSpec parse_pipeline(const Json& json, const fs::path& base_dir, const std::string& source,
                            bool check_request) {
  ObjectReader r(json, "");
  PipelineSpec spec;
  spec.source = source;
  spec.plan = parse_plan_entry(r.required("plan"), base_dir, check_request);
  if (const Json* p = r.optional("plant_model")) {
    spec.plant_model = load_model(*p, base_dir, "plant_model");
  }
  if (const Json* u = r.optional("uncertainty")) parse_box(*u, base_dir, spec);
  parse_profile(r, spec);
  if (const Json* c = r.optional("controller")) {
    spec.controller = parse_controller(*c, "controller");
  }
  parse_plants_and_simulation(r, spec);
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
