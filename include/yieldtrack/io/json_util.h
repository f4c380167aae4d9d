// Strict JSON reading for yieldtrack's input formats.
//
// Every format is parsed in one place (io/<format>_json.cpp) into a typed
// struct; the numerics never see JSON. These helpers make the parsing strict
// and the errors precise: every InputError carries the JSON path of the
// field ("scenario.controller.gamma"), the value found and the rule broken.
// Thread safety: the free functions are safe to call from any thread; an
// ObjectReader is a one-thread view of one object (it records the keys read).
#pragma once

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <yieldtrack/model/errors.h>

namespace yieldtrack::io {

using Json = nlohmann::json;

// Reads and parses a JSON file; a syntax error becomes an InputError naming
// the file, line and column; a number that overflows a double (1e999) names
// its JSON path; a missing file names the path.
Json read_json_file(const std::filesystem::path& path);
// Parses JSON text; `what` names the source in messages.
Json parse_json_text(const std::string& text, const std::string& what);

// Writes `text` to `path` atomically: a temporary file in the same folder,
// then a rename, so a reader never sees half a file and a failure loses nothing.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);
// The same for text produced by `write` straight into the temporary file.
void write_stream_atomically(const std::filesystem::path& path,
                             const std::function<void(std::ostream&)>& write);
// Arrays of numbers a writer takes from vectors instead of from the document:
// the document holds an empty array in the place of each (a placeholder whose
// address is the key), so that a long series is never copied into Json values.
using NumberArrays = std::vector<std::pair<const Json*, const std::vector<double>*>>;
void write_json_atomically(const std::filesystem::path& path, const Json& json,
                           const NumberArrays& arrays = {});

// A view of one JSON object with its path, that rejects unknown keys.
//   ObjectReader r(json, "model");
//   double A = r.required_number("age_max");
//   r.finish();   // throws InputError if a key was never read
class ObjectReader {
 public:
  ObjectReader(const Json& json, std::string path);

  const std::string& path() const { return path_; }
  std::string child_path(const std::string& key) const;
  bool has(const std::string& key) const;
  const Json& required(const std::string& key);  // marks the key as used
  const Json* optional(const std::string& key);  // nullptr when absent

  double required_number(const std::string& key);
  double optional_number(const std::string& key, double fallback);
  int optional_int(const std::string& key, int fallback);
  bool optional_bool(const std::string& key, bool fallback);
  std::string required_string(const std::string& key);
  std::string optional_string(const std::string& key, const std::string& fallback);
  std::vector<double> required_numbers(const std::string& key);

  // Throws InputError naming the first key not consumed ("$schema" is
  // allowed) and, when one is within two edits, the known key it probably
  // meant ("unknown key mortalty; did you mean mortality?").
  void finish() const;

 private:
  void know(const std::string& key) const;
  std::string unknown_key_rule(const std::string& key) const;

  const Json& json_;
  std::string path_;
  std::vector<std::string> used_;
  mutable std::vector<std::string> known_;  // every key asked for, present or not
};

// The key of `known` within two edits of `key` (the closest), or "".
std::string closest_key(const std::string& key, const std::vector<std::string>& known);

// Checked conversions of a JSON value at `path`.
double as_number(const Json& value, const std::string& path);
std::string as_string(const Json& value, const std::string& path);
std::vector<double> as_numbers(const Json& value, const std::string& path);
// A short printable form of a JSON value for error messages.
std::string brief(const Json& value);
// A finite number as itself, NaN and infinities as null (a number the
// computation could not determine, in a result).
Json number_or_null(double value);

// Rule helpers that throw InputError(path, value, rule).
double require_positive(double value, const std::string& path);
double require_nonnegative(double value, const std::string& path);

}  // namespace yieldtrack::io
