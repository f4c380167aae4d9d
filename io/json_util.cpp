#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yieldtrack/io/json_util.h>

namespace yieldtrack::io {
namespace {

// Line and column of a byte offset in `text` (both counted from 1).
std::pair<int, int> line_and_column(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

Json parse_json_text(const std::string& text, const std::string& what) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann reports the byte index just past the offending character.
    auto [line, column] = line_and_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string reason = e.what();
    auto pos = reason.find("syntax error");
    if (pos != std::string::npos) reason = reason.substr(pos);
    throw InputError(what, "",
                     "malformed JSON at line " + std::to_string(line) + ", column " +
                         std::to_string(column) + ": " + reason);
  }
}

Json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "file not found or not readable");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_text(buffer.str(), path.string());
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  fs::path target = path;
  if (target.has_parent_path() && !fs::exists(target.parent_path())) {
    throw InputError(path.string(), "", "the output folder does not exist");
  }
  fs::path temporary = target;
  temporary += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string(), "", "cannot write the output file");
    out << text;
    out.flush();
    if (!out) {
      fs::remove(temporary);
      throw InputError(path.string(), "", "writing the output file failed");
    }
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary);
    throw InputError(path.string(), "", "cannot move the output into place: " + ec.message());
  }
}

void write_json_atomically(const std::filesystem::path& path, const Json& json) {
  write_file_atomically(path, json.dump(2) + "\n");
}

ObjectReader::ObjectReader(const Json& json, std::string path)
    : json_(json), path_(std::move(path)) {
  if (!json_.is_object()) throw InputError(path_, brief(json_), "must be a JSON object");
}

std::string ObjectReader::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ObjectReader::has(const std::string& key) const { return json_.contains(key); }

const Json& ObjectReader::required(const std::string& key) {
  if (!json_.contains(key)) throw InputError(child_path(key), "", "is required but missing");
  used_.push_back(key);
  return json_.at(key);
}

const Json* ObjectReader::optional(const std::string& key) {
  if (!json_.contains(key)) return nullptr;
  used_.push_back(key);
  return &json_.at(key);
}

double ObjectReader::required_number(const std::string& key) {
  return as_number(required(key), child_path(key));
}

double ObjectReader::optional_number(const std::string& key, double fallback) {
  const Json* v = optional(key);
  return v ? as_number(*v, child_path(key)) : fallback;
}

int ObjectReader::optional_int(const std::string& key, int fallback) {
  const Json* v = optional(key);
  if (!v) return fallback;
  double x = as_number(*v, child_path(key));
  if (x != std::floor(x) || std::abs(x) > 1e9) {
    throw InputError(child_path(key), brief(*v), "must be a whole number");
  }
  return static_cast<int>(x);
}

bool ObjectReader::optional_bool(const std::string& key, bool fallback) {
  const Json* v = optional(key);
  if (!v) return fallback;
  if (!v->is_boolean()) throw InputError(child_path(key), brief(*v), "must be true or false");
  return v->get<bool>();
}

std::string ObjectReader::required_string(const std::string& key) {
  return as_string(required(key), child_path(key));
}

std::string ObjectReader::optional_string(const std::string& key, const std::string& fallback) {
  const Json* v = optional(key);
  return v ? as_string(*v, child_path(key)) : fallback;
}

std::vector<double> ObjectReader::required_numbers(const std::string& key) {
  return as_numbers(required(key), child_path(key));
}

void ObjectReader::finish() const {
  for (auto it = json_.begin(); it != json_.end(); ++it) {
    if (it.key() == "$schema") continue;  // names the file's JSON Schema, for editors
    if (std::find(used_.begin(), used_.end(), it.key()) == used_.end()) {
      throw InputError(child_path(it.key()), brief(it.value()),
                       "unknown key (check the spelling; see the README for the format)");
    }
  }
}

double as_number(const Json& value, const std::string& path) {
  if (!value.is_number()) throw InputError(path, brief(value), "must be a number");
  double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(path, brief(value), "must be finite");
  return x;
}

std::string as_string(const Json& value, const std::string& path) {
  if (!value.is_string()) throw InputError(path, brief(value), "must be a string");
  return value.get<std::string>();
}

std::vector<double> as_numbers(const Json& value, const std::string& path) {
  if (!value.is_array()) throw InputError(path, brief(value), "must be an array of numbers");
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(as_number(value[i], path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::string brief(const Json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

double require_positive(double value, const std::string& path) {
  if (!(value > 0)) throw InputError(path, format_number(value), "must be positive");
  return value;
}

double require_nonnegative(double value, const std::string& path) {
  if (!(value >= 0)) throw InputError(path, format_number(value), "must be non-negative");
  return value;
}

}  // namespace yieldtrack::io
