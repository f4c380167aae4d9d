// The text of Json::dump(indent), written straight into a string or a stream (see json_text.h).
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

// The text goes into `out`; with a stream, every finished element moves it
// there once it holds kChunk bytes, so that a large document is never held whole.
constexpr std::size_t kChunk = 1 << 15;

struct Writer {
  std::string& out;
  std::ostream* stream;
  int indent;

  void pass_on() {
    if (stream == nullptr || out.size() < kChunk) return;
    stream->write(out.data(), static_cast<std::streamsize>(out.size()));
    out.clear();
  }
  void value(const Json& json, int depth);
};

void Writer::value(const Json& json, int depth) {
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
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  // nlohmann's own shortest form (Grisu2) and layout, as dump() writes it.
  char buffer[64];
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, static_cast<std::size_t>(end - buffer));
}

std::string json_text(const Json& json, int indent) {
  std::string out;
  Writer{out, nullptr, indent}.value(json, 0);
  return out;
}

void write_json_text(std::ostream& stream, const Json& json, int indent) {
  std::string out;
  out.reserve(2 * kChunk);
  Writer{out, &stream, indent}.value(json, 0);
  out += '\n';
  stream.write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace yieldtrack::io
