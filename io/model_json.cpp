// The model JSON format -> ModelSpec -> AgeModel (see io/model_json.h).
#include <yieldtrack/io/model_json.h>

namespace yieldtrack::io {

namespace {

Calibration parse_calibration(const Json& json, const std::string& path) {
  ObjectReader reader(json, path);
  Calibration calibration;
  calibration.constant = reader.required_string("constant");
  calibration.equilibrium_dilution = reader.required_number("equilibrium_dilution");
  reader.finish();
  return calibration;
}

// {"time": "h", "biomass": "g/L"}: both optional, non-empty strings.
ModelUnits parse_units(const Json& json, const std::string& path) {
  ObjectReader reader(json, path);
  auto unit = [&reader](const std::string& key) {
    const std::string value = reader.optional_string(key, "");
    if (reader.has(key) && value.empty())
      throw InputError(reader.child_path(key), "\"\"", "must be a non-empty unit name, e.g. \"h\"");
    return value;
  };
  ModelUnits units{unit("time"), unit("biomass")};
  reader.finish();
  return units;
}

}  // namespace

Constants parse_constants(const Json& json, const std::string& path) {
  if (!json.is_object())
    throw InputError(path, brief(json), "must be an object {\"name\": number, ...}");
  Constants constants;
  for (auto it = json.begin(); it != json.end(); ++it)
    constants[it.key()] = as_number(it.value(), path + "." + it.key());
  return constants;
}

FunctionSpec parse_function_spec(const Json& json, const std::string& path) {
  FunctionSpec spec;
  spec.field = path;
  if (json.is_string()) {
    spec.formula = json.get<std::string>();
    return spec;
  }
  if (json.is_number()) {  // a constant written as a number is a formula too
    spec.formula = json.dump();
    return spec;
  }
  if (!json.is_object())
    throw InputError(path, brief(json),
                     "must be a formula string in a or a table {\"a\": [...], \"value\": [...]}");
  ObjectReader reader(json, path);
  spec.table_a = reader.required_numbers("a");
  spec.table_value = reader.required_numbers("value");
  reader.finish();
  if (spec.table_a.empty())
    throw InputError(reader.child_path("a"), "[]", "a table needs at least 2 points");
  return spec;
}

ModelSpec parse_model_spec(const Json& json, const std::string& path) {
  ObjectReader reader(json, path);
  ModelSpec spec;
  spec.path = path;
  spec.age_max = reader.required_number("age_max");
  spec.mortality =
      parse_function_spec(reader.required("mortality"), reader.child_path("mortality"));
  spec.birth_kernel =
      parse_function_spec(reader.required("birth_kernel"), reader.child_path("birth_kernel"));
  spec.output_weight =
      parse_function_spec(reader.required("output_weight"), reader.child_path("output_weight"));
  if (const Json* constants = reader.optional("constants"))
    spec.constants = parse_constants(*constants, reader.child_path("constants"));
  const std::vector<double> bounds = reader.required_numbers("dilution_bounds");
  if (bounds.size() != 2)
    throw InputError(reader.child_path("dilution_bounds"),
                     std::to_string(bounds.size()) + " numbers", "must be [D_min, D_max]");
  spec.dilution_min = bounds[0];
  spec.dilution_max = bounds[1];
  if (const Json* calibrate = reader.optional("calibrate"))
    spec.calibrate = parse_calibration(*calibrate, reader.child_path("calibrate"));
  if (const Json* units = reader.optional("units"))
    spec.units = parse_units(*units, reader.child_path("units"));
  reader.finish();
  return spec;
}

Json units_to_json(const ModelUnits& units) {
  auto text = [](const std::string& unit) { return unit.empty() ? Json(nullptr) : Json(unit); };
  return {{"time", text(units.time)}, {"biomass", text(units.biomass)}};
}

void check_same_units(const ModelUnits& model, const ModelUnits& plant, const std::string& path) {
  auto check = [&](const std::string& a, const std::string& b, const std::string& key) {
    if (!a.empty() && !b.empty() && a != b)
      throw InputError(path + ".units." + key, "\"" + b + "\"",
                       "must be the planning model's unit \"" + a + "\" (units are labels only)");
  };
  check(model.time, plant.time, "time");
  check(model.biomass, plant.biomass, "biomass");
}

AgeModel load_model_file(const std::filesystem::path& file) {
  return build_model(parse_model_spec(read_json_file(file), ""));
}

AgeModel load_model(const Json& json, const std::filesystem::path& base_dir,
                    const std::string& path) {
  if (json.is_object()) return build_model(parse_model_spec(json, path));
  if (!json.is_string())
    throw InputError(path, brief(json), "must be a model file name or an inline model object");
  std::filesystem::path file = json.get<std::string>();
  if (file.is_relative()) file = base_dir / file;
  Json content;
  try {
    content = read_json_file(file);
  } catch (const InputError& error) {
    throw InputError(path, "\"" + file.string() + "\"", error.rule());
  }
  return build_model(parse_model_spec(content, path));
}

}  // namespace yieldtrack::io
