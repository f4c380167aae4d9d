// json_text: nlohmann's dump(indent) layout, doubles in their shortest digits
// that read back exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <yieldtrack/io/json_text.h>

namespace yieldtrack::io {
namespace {

std::string number_text(double x) {
  std::string s;
  append_json_number(s, x);
  return s;
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// The significant digits of a number's text (no sign, point, leading zeros or exponent).
std::string significant_digits(const std::string& text) {
  std::string digits;
  for (char c : text.substr(0, text.find('e')))
    if (c >= '0' && c <= '9' && !(digits.empty() && c == '0')) digits += c;
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  return digits;
}

// Each finite double reads back bit for bit (through strtod, independent of
// the writer); no shorter decimal reads back to it (printf's correctly rounded
// digits, one fewer); it has at most the digits of dump(), and wherever the
// digits agree the text is dump()'s, character for character.
TEST(JsonText, DoublesAreShortestInDumpsLayoutAndReadBackExactly) {
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int fewer_digits_than_dump = 0;
  for (int i = 0; i < 100000; ++i) {
    double x;
    if (i % 2 == 0) {  // any bit pattern: every exponent
      std::uint64_t b = random();
      std::memcpy(&x, &b, sizeof x);
      if (!std::isfinite(x)) continue;
    } else {  // values like the outputs: moderate magnitudes
      x = unit(random) * std::pow(10.0, static_cast<int>(random() % 24) - 12);
    }
    const std::string text = number_text(x), dump = Json(x).dump();
    ASSERT_EQ(bits(std::strtod(text.c_str(), nullptr)), bits(x)) << text;
    const std::string digits = significant_digits(text), dump_digits = significant_digits(dump);
    ASSERT_LE(digits.size(), dump_digits.size()) << text << " vs " << dump;
    if (digits == dump_digits)
      ASSERT_EQ(text, dump);
    else
      ++fewer_digits_than_dump;
    if (digits.size() > 1) {
      char shorter[40];
      std::snprintf(shorter, sizeof shorter, "%.*e", static_cast<int>(digits.size()) - 2, x);
      ASSERT_NE(bits(std::strtod(shorter, nullptr)), bits(x)) << text << ": " << shorter;
    }
  }
  EXPECT_LT(fewer_digits_than_dump, 200);  // Grisu2 is shortest nearly always
}

// The shortest correctly rounded digits of x that read back to it, found by
// glibc's printf (exact decimal conversion, an algorithm independent of the
// writer's std::to_chars): those of the first precision that round-trips.
std::string printf_shortest_digits(double x) {
  char text[40];
  for (int precision = 0; precision < 17; ++precision) {
    std::snprintf(text, sizeof text, "%.*e", precision, x);
    if (bits(std::strtod(text, nullptr)) == bits(x)) break;
  }
  return significant_digits(text);
}

// The digits are the shortest that read back, and the nearest to x among
// those (printf's correctly rounded ones), for every kind of double: any bit
// pattern, outputs' magnitudes, grid values like t = 5.12, integers, powers
// of ten and the ends of the range. Only where the nearest decimal of the
// shortest length does not read back (at a power of two, where the doubles
// below are closer together) may the writer's be shorter than printf's.
TEST(JsonText, DigitsAreTheShortestNearestOnes) {
  std::mt19937_64 random(7);
  std::vector<double> values{5e-324,
                             2.2250738585072009e-308,
                             2.2250738585072014e-308,
                             std::numeric_limits<double>::max(),
                             9007199254740993.0,
                             1e23};
  for (int e = -320; e <= 308; ++e) values.push_back(std::pow(10.0, e));
  for (int e = -1074; e <= 1023; ++e) values.push_back(std::ldexp(1.0, e));
  for (int i = 0; i < 100000; ++i) {
    std::uint64_t b = random();
    double x;
    std::memcpy(&x, &b, sizeof x);
    values.push_back(x);
    values.push_back(static_cast<double>(b % 200001) / 100.0);
    values.push_back(static_cast<double>(b >> (b % 64)));
    values.push_back((static_cast<double>(b % 1000000) + 0.5) *
                     std::pow(10.0, static_cast<int>(b % 40) - 20));
  }
  int shorter_at_powers_of_two = 0;
  for (double x : values) {
    if (!std::isfinite(x) || x == 0) continue;
    const std::string text = number_text(x);
    ASSERT_EQ(bits(std::strtod(text.c_str(), nullptr)), bits(x)) << text;
    const std::string digits = significant_digits(text), nearest = printf_shortest_digits(x);
    if (digits == nearest) continue;
    int exponent = 0;
    ASSERT_EQ(std::frexp(std::abs(x), &exponent), 0.5) << text << " vs printf's " << nearest;
    ASSERT_LT(digits.size(), nearest.size()) << text << " vs printf's " << nearest;
    ++shorter_at_powers_of_two;
  }
  EXPECT_LT(shorter_at_powers_of_two, 200);
}

TEST(JsonText, LaysOutSpecialNumbersLikeDump) {
  for (double x :
       {0.0, -0.0, 1.0, -2.0, 12.5, 0.1, 1e-4, 1.5e-5, 1e15, 1e16, 123456789012345.0,
        1234567890123456.0, 5e-324, std::numeric_limits<double>::max(), 2.0e20, 0.00125, -3.25e-7})
    EXPECT_EQ(number_text(x), Json(x).dump()) << x;
  EXPECT_EQ(number_text(std::nan("")), "null");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "null");
}

TEST(JsonText, SameTextAsDumpForEveryKindOfValue) {
  const Json json = Json::parse(R"json({
    "empty object": {}, "empty array": [], "null": null, "flags": [true, false],
    "integers": [0, -7, 18446744073709551615, 9223372036854775807],
    "doubles": [0.5, -1.25e-9, 3.0, 1e300],
    "strings": ["plain", "tab\tquote\"back\\slash", "\u00e9t\u00e9 \u2264", "\u0001"],
    "nested": {"a": [[1, 2], {"b": {"c": []}}], "z": "last"},
    "key with \"quotes\"": 1
  })json");
  EXPECT_EQ(json_text(json, 2), json.dump(2));
  EXPECT_EQ(json_text(json, 4), json.dump(4));
  EXPECT_EQ(json_text(Json(2.5)), "2.5");
  EXPECT_EQ(Json::parse(json_text(json)), json);
}

// A document many times the 32 KiB piece write_json_text hands on at a time:
// the pieces join up to the text written as one string, nothing lost or
// doubled at the seams, and it reads back as the document.
TEST(JsonText, StreamedInPiecesSameTextAsOneString) {
  Json series = Json::object();
  for (const char* name : {"t", "y", "z"}) {
    Json values = Json::array();
    for (int i = 0; i < 5000; ++i) values.push_back(std::sin(0.37 * i) * std::exp(0.01 * i));
    series[name] = values;
  }
  const Json json = {{"series", series}, {"note", "after the series"}, {"count", 5000}};
  std::ostringstream stream;
  write_json_text(stream, json, 2);
  ASSERT_GT(stream.str().size(), std::size_t{4} << 15);
  EXPECT_EQ(stream.str(), json_text(json, 2) + "\n");
  EXPECT_EQ(Json::parse(stream.str()), json);
}

// Placeholders filled from vectors at any depth (an empty vector, a nested
// array, a placeholder next to a real empty array) read as the full document.
TEST(JsonText, NumberArraysFromVectorsSameTextAsTheirJson) {
  const std::vector<double> t{0.0, 0.01, 0.25, 1e-7, -3.5e20}, none, one{2.0};
  Json full = {{"series", {{"t", t}, {"none", none}, {"deep", {{"one", one}}}}},
               {"empty", Json::array()}};
  Json sparse = {
      {"series",
       {{"t", Json::array()}, {"none", Json::array()}, {"deep", {{"one", Json::array()}}}}},
      {"empty", Json::array()}};
  const NumberArrays arrays{{&sparse["series"]["t"], &t},
                            {&sparse["series"]["none"], &none},
                            {&sparse["series"]["deep"]["one"], &one}};
  for (int indent : {2, 4}) {
    std::ostringstream stream;
    write_json_text(stream, sparse, indent, arrays);
    EXPECT_EQ(stream.str(), full.dump(indent) + "\n");
  }
}

TEST(JsonText, InvalidUtf8IsRejectedAsByDump) {
  const Json json = {{"bad", std::string("\xff")}};
  EXPECT_THROW(json_text(json), Json::type_error);
}

}  // namespace
}  // namespace yieldtrack::io
