#include <yieldtrack/io/loop_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/model/age_model.h>

namespace yieldtrack::io {
namespace {

AgeFunction time_function(const Json& json, const std::string& path, const Constants& constants) {
  std::string formula = json.is_number() ? json.dump() : as_string(json, path);
  return make_function({formula, {}, {}, path}, constants, "t");
}

}  // namespace

OpenLoopOptions parse_open_loop_dilution(const Json& json, const std::string& path,
                                         const Constants& constants) {
  if (json.is_string() && json.get<std::string>() == "reference") return {std::nullopt, true};
  if (json.is_object()) {
    ObjectReader r(json, path);
    std::vector<double> t = r.required_numbers("t"), d = r.required_numbers("D");
    r.finish();
    if (t.size() != d.size()) {
      throw InputError(r.child_path("D"), std::to_string(d.size()) + " values",
                       "must have as many values as t (" + std::to_string(t.size()) + ")");
    }
    return {make_function({"", t, d, path}, constants, "t"), false};
  }
  if (!json.is_string() && !json.is_number()) {
    throw InputError(path, brief(json),
                     "must be a formula in t, {\"t\": [...], \"D\": [...]} or \"reference\"");
  }
  return {time_function(json, path, constants), false};
}

ControllerOptions parse_loop_controller(const Json& json, const Constants& constants) {
  Json feedback = json;
  std::optional<OpenLoopOptions> open_loop;
  if (json.is_object()) {
    const std::string type = json.contains("type") ? as_string(json["type"], "controller.type")
                                                   : std::string("feedback");
    if (type == "open_loop") {
      if (!json.contains("dilution"))
        throw InputError("controller.dilution", "", "is required for an open-loop controller");
      open_loop = parse_open_loop_dilution(json["dilution"], "controller.dilution", constants);
    } else if (type != "feedback") {
      throw InputError("controller.type", type, "must be \"feedback\" or \"open_loop\"");
    } else if (json.contains("dilution")) {
      throw InputError("controller.dilution", brief(json["dilution"]),
                       "is for \"type\": \"open_loop\" only");
    }
    feedback.erase("type");
    feedback.erase("dilution");
  }
  ControllerOptions c = parse_controller(feedback, "controller");
  c.open_loop = open_loop;
  return c;
}

void parse_measurement(const Json& json, ClosedLoopOptions& options,
                       ControllerOptions& controller) {
  ObjectReader r(json, "measurement");
  MeasurementOptions& m = options.measurement;
  if (const Json* noise = r.optional("noise")) {
    ObjectReader n(*noise, r.child_path("noise"));
    m.relative_sd =
        require_nonnegative(n.required_number("relative_sd"), n.child_path("relative_sd"));
    double seed = n.optional_number("seed", 1.0);
    if (!(seed >= 0) || seed != std::floor(seed) || seed > 9007199254740992.0) {
      throw InputError(n.child_path("seed"), format_number(seed), "must be a non-negative integer");
    }
    m.seed = static_cast<std::uint64_t>(seed);
    n.finish();
  }
  m.delay = require_nonnegative(r.optional_number("delay", 0.0), r.child_path("delay"));
  if (r.has("sample_period")) {
    double period =
        require_nonnegative(r.required_number("sample_period"), r.child_path("sample_period"));
    if (controller.sample_period > 0 && controller.sample_period != period) {
      throw InputError(r.child_path("sample_period"), format_number(period),
                       "differs from controller.sample_period " +
                           format_number(controller.sample_period) + " (give it once)");
    }
    controller.sample_period = period;
  }
  r.finish();
  validate_measurement(m, controller.sample_period);
}

ActuatorOptions parse_actuator(const Json& json) {
  ObjectReader r(json, "actuator");
  ActuatorOptions a;
  a.slew = r.required_number("slew");
  a.time_constant = r.optional_number("time_constant", a.time_constant);
  r.finish();
  validate_actuator(a);
  return a;
}

ProductionOptions parse_production(const Json& json, const Constants& constants) {
  ObjectReader r(json, "production");
  ProductionOptions p;
  if (const Json* w = r.optional("weight"))
    p.weight = time_function(*w, r.child_path("weight"), constants);
  if (const Json* d = r.optional("demand"))
    p.demand = time_function(*d, r.child_path("demand"), constants);
  if (const Json* b = r.optional("bounds")) {
    ObjectReader br(*b, r.child_path("bounds"));
    if (br.has("y_min"))
      p.y_min = require_positive(br.required_number("y_min"), br.child_path("y_min"));
    if (br.has("y_max"))
      p.y_max = require_positive(br.required_number("y_max"), br.child_path("y_max"));
    br.finish();
    if (p.y_min && p.y_max && !(*p.y_min < *p.y_max)) {
      throw InputError(br.child_path("y_max"), format_number(*p.y_max),
                       "must exceed y_min = " + format_number(*p.y_min));
    }
  }
  r.finish();
  return p;
}

Json production_to_json(const ProductionReport& p) {
  auto number = [](const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); };
  Json violations = nullptr;
  if (p.capacity_violations) {
    violations = Json::array();
    for (auto [a, b] : *p.capacity_violations) violations.push_back({a, b});
  }
  return {{"harvest", p.harvest},
          {"revenue", number(p.revenue)},
          {"demand_misfit", number(p.demand_misfit)},
          {"capacity_violations", violations}};
}

Json loop_to_json(const ControllerOptions& c, const ClosedLoopOptions& o) {
  Json controller = {{"type", c.is_open_loop() ? "open_loop" : "feedback"}};
  if (c.is_open_loop()) {
    controller["dilution"] = c.open_loop->from_reference ? std::string("reference")
                                                         : c.open_loop->dilution->description();
  }
  Json measurement = {{"relative_sd", o.measurement.relative_sd},
                      {"seed", o.measurement.seed},
                      {"delay", o.measurement.delay},
                      {"sample_period", c.sample_period}};
  Json actuator = o.actuator.active()
                      ? Json{{"slew", o.actuator.slew}, {"time_constant", o.actuator.time_constant}}
                      : Json(nullptr);
  return {{"controller", controller},
          {"measurement", measurement},
          {"actuator", actuator},
          {"metrics_against", "noise-free plant output y"}};
}

}  // namespace yieldtrack::io
