// JSON paths: parsing, lookup, substitution and inlining of file references.
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/json_path.h>

namespace yieldtrack::study {

namespace {

std::size_t parse_index(const std::string& text, const std::string& path,
                        const std::string& field) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(field, path, "an array index must be a non-negative integer in [...]");
  return static_cast<std::size_t>(std::stoul(text));
}

// The content of a JSON file, with the file references it holds ("model",
// "plant_model", "plan") made relative to `base_dir`'s frame: absolute.
io::Json inlined_file(const std::filesystem::path& file) {
  io::Json content = io::read_json_file(file);
  if (!content.is_object()) return content;
  for (const char* key : {"model", "plant_model", "plan"})
    if (content.contains(key) && content[key].is_string())
      content[key] = std::filesystem::absolute(file.parent_path() / content[key].get<std::string>())
                         .lexically_normal()
                         .string();
  return content;
}

}  // namespace

std::vector<PathStep> parse_json_path(const std::string& path, const std::string& field) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i <= path.size()) {
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty())
      throw InputError(field, "\"" + path + "\"",
                       "a path is keys joined by '.' with [i] for array elements, "
                       "e.g. \"controller.gamma\"");
    steps.emplace_back(key);
    i = end;
    while (i != std::string::npos && i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos)
        throw InputError(field, "\"" + path + "\"", "an array index needs a closing ]");
      steps.emplace_back(parse_index(path.substr(i + 1, close - i - 1), path, field));
      i = close + 1;
    }
    if (i == std::string::npos || i >= path.size()) break;
    if (path[i] != '.')
      throw InputError(field, "\"" + path + "\"", "expected '.' or '[' after ']'");
    ++i;
  }
  return steps;
}

const io::Json* find_at(const io::Json& json, const std::vector<PathStep>& steps) {
  const io::Json* node = &json;
  for (const PathStep& step : steps) {
    if (const auto* key = std::get_if<std::string>(&step)) {
      if (!node->is_object() || !node->contains(*key)) return nullptr;
      node = &(*node)[*key];
    } else {
      const std::size_t index = std::get<std::size_t>(step);
      if (!node->is_array() || index >= node->size()) return nullptr;
      node = &(*node)[index];
    }
  }
  return node;
}

void set_at(io::Json& json, const std::vector<PathStep>& steps, io::Json value,
            const std::string& path, const std::string& field) {
  io::Json* node = &json;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const bool last = s + 1 == steps.size();
    if (const auto* key = std::get_if<std::string>(&steps[s])) {
      if (!node->is_object() || (!last && !node->contains(*key)))
        throw InputError(field, "\"" + path + "\"",
                         "the base has no field '" + *key + "' there (unknown path)");
      node = &(*node)[*key];
    } else {
      const std::size_t index = std::get<std::size_t>(steps[s]);
      if (!node->is_array() || index >= node->size())
        throw InputError(field, "\"" + path + "\"",
                         "the base has no array element [" + std::to_string(index) + "] there");
      node = &(*node)[index];
    }
  }
  *node = std::move(value);
}

void inline_files_along(io::Json& json, const std::vector<PathStep>& steps,
                        const std::filesystem::path& base_dir) {
  io::Json* node = &json;
  for (std::size_t s = 0; s + 1 < steps.size(); ++s) {
    const auto* key = std::get_if<std::string>(&steps[s]);
    if (key && node->is_object() && node->contains(*key)) {
      node = &(*node)[*key];
    } else if (!key && node->is_array() && std::get<std::size_t>(steps[s]) < node->size()) {
      node = &(*node)[std::get<std::size_t>(steps[s])];
    } else {
      return;
    }
    if (node->is_string()) {
      const std::filesystem::path file = base_dir / node->get<std::string>();
      if (file.extension() == ".json" && std::filesystem::is_regular_file(file))
        *node = inlined_file(file);
    }
  }
}

}  // namespace yieldtrack::study
