// The text of Json::dump(indent), written straight into a string or a stream (see json_text.h).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ostream>
#include <vector>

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

// "e+05", "e-07", "e+100": the exponent as nlohmann writes it.
char* append_exponent(char* out, int e) {
  *out++ = 'e';
  *out++ = e < 0 ? '-' : '+';
  e = std::abs(e);
  if (e >= 100) *out++ = static_cast<char>('0' + e / 100), e %= 100;
  *out++ = static_cast<char>('0' + e / 10);
  *out++ = static_cast<char>('0' + e % 10);
  return out;
}

// The digits of a number travel in blocks of kDigitBlock chars, copied
// whole (a few moves, no loop, no call); the text keeps the ones it needs.
constexpr int kDigitBlock = 24;

char* put_digits(char* out, const char* digits, int count) {
  std::memcpy(out, digits, kDigitBlock);
  return out + count;
}

// The shortest decimal digits d_1..d_k of x > 0 (finite) that read back to
// x, at the start of `digits` (2 kDigitBlock chars); returns k and sets n so
// that x = 0.d_1...d_k 10^n. std::to_chars in scientific form without a
// precision writes the shortest digits that round-trip, the nearest to x
// when several are as short (C++17 [charconv.to.chars]); they are unique.
int shortest_digits(double x, char* digits, int& n) {
  char scientific[32];  // "d.ddde+XX", "de-XX" or with a three-digit exponent
  const char* end =
      std::to_chars(scientific, scientific + sizeof scientific, x, std::chars_format::scientific)
          .ptr;
  const char* e = end[-4] == 'e' ? end - 4 : end - 5;
  int exponent = 0;
  for (const char* c = e + 2; c != end; ++c) exponent = 10 * exponent + (*c - '0');
  n = (e[1] == '-' ? -exponent : exponent) + 1;
  digits[0] = scientific[0];
  const char* rest = scientific + 2;
  return 1 + static_cast<int>(std::copy(rest, std::max(rest, e), digits + 1) - (digits + 1));
}

// The text of x in Json(x).dump()'s layout, into `buffer` (kNumberChars):
// the shortest digits d_1..d_k that read back to x with the decimal point
// after position n, written "d.dd" or "dd00.0" for 0 < n <= 15, "0.000dd"
// for -3 <= n <= 0, else "d.ddde+XX"; NaN and infinities as null.
char* number_chars(char* buffer, double x) {
  if (!std::isfinite(x)) return std::copy_n("null", 4, buffer);
  char* out = buffer;
  if (std::signbit(x)) *out++ = '-', x = -x;
  if (x == 0) return std::copy_n("0.0", 3, out);
  char digits[2 * kDigitBlock] = {};
  int n = 0;
  const int k = shortest_digits(x, digits, n);
  if (0 < n && n <= 15) {
    if (k <= n) {  // dd00.0
      put_digits(out, digits, k);
      std::memset(out + k, '0', 16);
      out += n;
      return std::copy_n(".0", 2, out);
    }
    out = put_digits(out, digits, n);  // dd.dd
    *out++ = '.';
    return put_digits(out, digits + n, k - n);
  }
  if (-4 < n && n <= 0) {  // 0.000dd
    std::memcpy(out, "0.000", 5);
    return put_digits(out + 2 - n, digits, k);
  }
  *out++ = digits[0];  // d.ddd or d
  if (k > 1) *out++ = '.', out = put_digits(out, digits + 1, k - 1);
  return append_exponent(out, n - 1);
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

// [x0, x1, ...] one number a line, as value() lays out a Json array of them:
// each number is written after its separator into one buffer, appended once.
void Writer::numbers(const std::vector<double>& values, int depth) {
  if (values.empty()) {
    out += "[]";
    return;
  }
  const std::size_t margin = static_cast<std::size_t>(indent) * (depth + 1);
  std::vector<char> line(2 + margin + kNumberChars);  // ",\n", the margin, the number
  line[0] = ',', line[1] = '\n';
  std::fill_n(line.begin() + 2, margin, ' ');
  char* digits = line.data() + 2 + margin;
  out += "[\n";
  out.append(margin, ' ');
  out.append(digits, static_cast<std::size_t>(number_chars(digits, values[0]) - digits));
  for (std::size_t i = 1; i < values.size(); ++i) {
    out.append(line.data(),
               static_cast<std::size_t>(number_chars(digits, values[i]) - line.data()));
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
