#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <memory>
#include <sstream>

#include <yieldtrack/io/json_text.h>
#include <yieldtrack/io/json_util.h>
#include <yieldtrack/io/temporary_files.h>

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

// The JSON path of the value being read, tracked through a SAX pass: used to
// name the field of a number that overflows a double (the DOM parser only
// knows the byte offset).
class PathTracker : public nlohmann::json_sax<Json> {
 public:
  std::string failed_path;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& name) override {
    levels_.back().key = name;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    failed_path = path();
    return false;
  }

 private:
  struct Level {
    bool array = false;
    std::size_t index = 0;
    std::string key;
  };
  bool value() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return true;
  }
  bool open(bool array) {
    levels_.push_back({array, 0, ""});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return value();
  }
  std::string path() const {
    std::string out;
    for (const Level& level : levels_) {
      if (level.array) {
        out.push_back('[');
        out.append(std::to_string(level.index));
        out.push_back(']');
      } else if (!level.key.empty()) {
        if (!out.empty()) out.push_back('.');
        out.append(level.key);
      }
    }
    return out;
  }
  std::vector<Level> levels_;
};

// The number token at the failure, e.g. "1e999", from nlohmann's message.
std::string quoted_token(const std::string& message) {
  const auto open = message.find('\'');
  const auto close = message.rfind('\'');
  if (open == std::string::npos || close <= open) return "";
  return message.substr(open + 1, close - open - 1);
}

// Edit distance between two keys (insertions, deletions, substitutions and
// swaps of neighbours each count 1: "kidn" is one edit from "kind").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// Refuses a key given twice in one object (JSON keeps the last value without a
// word): a parser callback that sees every key, with the JSON path so far.
class DuplicateKeys {
 public:
  explicit DuplicateKeys(const std::string& what) : what_(what) {}
  bool operator()(int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
        levels_.push_back({false, 0, {}, {}});
        break;
      case Json::parse_event_t::array_start:
        levels_.push_back({true, 0, {}, {}});
        break;
      case Json::parse_event_t::key: {
        Level& level = levels_.back();
        level.key = parsed.get<std::string>();
        if (std::find(level.seen.begin(), level.seen.end(), level.key) != level.seen.end())
          throw InputError(path(), "\"" + level.key + "\"",
                           "duplicate key in " + what_ +
                               ": this object gives it twice (JSON would keep the last value "
                               "silently); keep one");
        level.seen.push_back(level.key);
        break;
      }
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        levels_.pop_back();
        next_element();
        break;
      case Json::parse_event_t::value:
        next_element();
        break;
    }
    return true;
  }

 private:
  struct Level {
    bool array = false;
    std::size_t index = 0;
    std::string key;
    std::vector<std::string> seen;
  };
  void next_element() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
  }
  std::string path() const {
    std::string out;
    for (const Level& level : levels_) {
      if (level.array) {
        out += "[" + std::to_string(level.index) + "]";
      } else if (!level.key.empty()) {
        out += (out.empty() ? "" : ".") + level.key;
      }
    }
    return out;
  }
  const std::string& what_;
  std::vector<Level> levels_;
};

}  // namespace

Json parse_json_text(const std::string& text, const std::string& what) {
  try {
    return Json::parse(text, DuplicateKeys(what));
  } catch (const Json::parse_error& e) {
    // nlohmann reports the byte index just past the offending character.
    auto [line, column] = line_and_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string reason = e.what();
    auto pos = reason.find("syntax error");
    if (pos != std::string::npos) reason = reason.substr(pos);
    throw InputError(what, "",
                     "malformed JSON at line " + std::to_string(line) + ", column " +
                         std::to_string(column) + ": " + reason);
  } catch (const Json::out_of_range& e) {  // a number beyond the range of a double
    PathTracker tracker;
    Json::sax_parse(text, &tracker);
    const std::string field = tracker.failed_path.empty() ? what : tracker.failed_path;
    throw InputError(field, quoted_token(e.what()),
                     "number overflows the range of a double (|x| < 1.8e308)" +
                         (field == what ? std::string() : " in " + what));
  }
}

std::string closest_key(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;  // suggest only keys within 2 edits
  for (const std::string& candidate : known) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance && 2 * d < std::max(key.size(), candidate.size())) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

Json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "file not found or not readable");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_text(buffer.str(), path.string());
}

void write_stream_atomically(const std::filesystem::path& path,
                             const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path& target = path;
  if (target.has_parent_path() && !fs::exists(target.parent_path())) {
    throw InputError(path.string(), "", "the output folder does not exist");
  }
  remove_stale_temporaries(target);  // left by a process that was killed
  const fs::path temporary = temporary_path(target);
  const RegisteredTemporary registered(temporary);  // unlinked on SIGINT/SIGTERM
  const auto discard = [&] {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  };
  try {
    // Not zero-filled: only the pages the stream writes into are touched (a
    // document written in one block bypasses the buffer).
    constexpr std::size_t kBufferSize = 1 << 16;
    const auto buffer = std::make_unique_for_overwrite<char[]>(kBufferSize);
    std::ofstream out;
    out.rdbuf()->pubsetbuf(buffer.get(), static_cast<std::streamsize>(kBufferSize));
    out.open(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string(), "", "cannot write the output file");
    write(out);
    out.flush();
    if (!out) throw InputError(path.string(), "", "writing the output file failed");
  } catch (...) {
    discard();
    throw;
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    discard();
    throw InputError(path.string(), "", "cannot move the output into place: " + ec.message());
  }
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  write_stream_atomically(path, [&](std::ostream& out) { out << text; });
}

void write_json_atomically(const std::filesystem::path& path, const Json& json,
                           const NumberArrays& arrays) {
  // Laid out as dump(2) (json_text.h) and written in 32 KiB pieces: nlohmann's
  // stream adapter costs one ostream::write (with its sentry) per token.
  write_stream_atomically(path, [&](std::ostream& out) { write_json_text(out, json, 2, arrays); });
}

ObjectReader::ObjectReader(const Json& json, std::string path)
    : json_(json), path_(std::move(path)) {
  if (!json_.is_object()) throw InputError(path_, brief(json_), "must be a JSON object");
}

std::string ObjectReader::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ObjectReader::know(const std::string& key) const {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}

bool ObjectReader::has(const std::string& key) const {
  know(key);
  return json_.contains(key);
}

const Json& ObjectReader::required(const std::string& key) {
  know(key);
  if (!json_.contains(key)) {
    for (auto it = json_.begin(); it != json_.end(); ++it) {  // a misspelt key?
      if (!closest_key(it.key(), {key}).empty() &&
          std::find(known_.begin(), known_.end(), it.key()) == known_.end()) {
        throw InputError(child_path(it.key()), brief(it.value()),
                         "unknown key " + it.key() + "; did you mean " + key + "?");
      }
    }
    throw InputError(child_path(key), "", "is required but missing");
  }
  used_.push_back(key);
  return json_.at(key);
}

const Json* ObjectReader::optional(const std::string& key) {
  know(key);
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
      throw InputError(child_path(it.key()), brief(it.value()), unknown_key_rule(it.key()));
    }
  }
}

std::string ObjectReader::unknown_key_rule(const std::string& key) const {
  const std::string suggestion = closest_key(key, known_);
  if (!suggestion.empty()) return "unknown key " + key + "; did you mean " + suggestion + "?";
  std::string list;
  for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
  return "unknown key " + key + (list.empty() ? "" : "; the keys here are " + list);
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

Json number_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

}  // namespace yieldtrack::io
