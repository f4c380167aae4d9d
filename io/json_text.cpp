// The text of Json::dump(indent), written straight into a string or a stream (see json_text.h).
#include <algorithm>
#include <cmath>
#include <ostream>

#include <yieldtrack/io/json_text.h>

namespace yieldtrack::io {

namespace {

bool plain(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c >= 0x80 || c == '"' || c == '\\') return false;
  return true;
}

void append_string(std::string& out, const std::string& s) {
  if (!plain(s)) {  // escapes and UTF-8 checks exactly as nlohmann does them
    out += Json(s).dump();
    return;
  }
  out += '"';
  out += s;
  out += '"';
}

constexpr std::size_t kNumberChars = 64;

// The text of x as Json(x).dump() writes it, into `buffer` (kNumberChars):
// nlohmann's own shortest form (Grisu2) and layout; NaN and infinities as null.
char* number_chars(char* buffer, double x) {
  if (!std::isfinite(x)) return std::copy_n("null", 4, buffer);
  return nlohmann::detail::to_chars(buffer, buffer + kNumberChars, x);
}

// The text goes into `out`; with a stream, every finished element moves it
// there once it holds kChunk bytes, so that a large document is never held whole.
constexpr std::size_t kChunk = 1 << 15;

struct Writer {
  std::string& out;
  std::ostream* stream;
  int indent;
  const NumberArrays* arrays = nullptr;

  void pass_on() {
    if (stream == nullptr || out.size() < kChunk) return;
    stream->write(out.data(), static_cast<std::streamsize>(out.size()));
    out.clear();
  }
  void value(const Json& json, int depth);
  void numbers(const std::vector<double>& values, int depth);
  const std::vector<double>* numbers_of(const Json& json) const {
    if (arrays == nullptr || !json.is_array() || !json.empty()) return nullptr;
    for (const auto& [placeholder, values] : *arrays)
      if (placeholder == &json) return values;
    return nullptr;
  }
};

// [x0, x1, ...] one number a line, as value() lays out a Json array of them.
void Writer::numbers(const std::vector<double>& values, int depth) {
  if (values.empty()) {
    out += "[]";
    return;
  }
  const std::size_t margin = static_cast<std::size_t>(indent) * (depth + 1);
  const std::string separator = ",\n" + std::string(margin, ' ');
  out += "[\n";
  out.append(margin, ' ');
  char digits[kNumberChars];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += separator;
    out.append(digits, static_cast<std::size_t>(number_chars(digits, values[i]) - digits));
    if (i % 512 == 511) pass_on();
  }
  out += '\n';
  out.append(static_cast<std::size_t>(indent) * depth, ' ');
  out += ']';
}

void Writer::value(const Json& json, int depth) {
  if (const std::vector<double>* values = numbers_of(json)) return numbers(*values, depth);
  switch (json.type()) {
    case Json::value_t::object:
    case Json::value_t::array: {
      const bool object = json.is_object();
      if (json.empty()) {
        out += object ? "{}" : "[]";
        return;
      }
      out += object ? "{\n" : "[\n";
      bool first = true;
      for (auto it = json.begin(); it != json.end(); ++it) {
        if (!first) out += ",\n";
        first = false;
        out.append(static_cast<std::size_t>(indent) * (depth + 1), ' ');
        if (object) {
          append_string(out, it.key());
          out += ": ";
        }
        value(*it, depth + 1);
        pass_on();
      }
      out += '\n';
      out.append(static_cast<std::size_t>(indent) * depth, ' ');
      out += object ? '}' : ']';
      return;
    }
    case Json::value_t::number_float:
      append_json_number(out, json.get<double>());
      return;
    case Json::value_t::string:
      append_string(out, json.get_ref<const std::string&>());
      return;
    default:  // null, booleans, integers, binary: nlohmann's text
      out += json.dump();
      return;
  }
}

}  // namespace

void append_json_number(std::string& out, double x) {
  char digits[kNumberChars];
  out.append(digits, static_cast<std::size_t>(number_chars(digits, x) - digits));
}

std::string json_text(const Json& json, int indent) {
  std::string out;
  Writer{out, nullptr, indent}.value(json, 0);
  return out;
}

void write_json_text(std::ostream& stream, const Json& json, int indent,
                     const NumberArrays& arrays) {
  std::string out;
  out.reserve(2 * kChunk);
  Writer{out, &stream, indent, &arrays}.value(json, 0);
  out += '\n';
  stream.write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace yieldtrack::io
