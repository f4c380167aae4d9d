// Identifier tokens of a formula text (identify/formula_names.h).
#include "identify/formula_names.h"

#include <cctype>

namespace yieldtrack::identify_detail {
namespace {

bool starts_name(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool inside_name(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The end of the numeric literal starting at `i` (digits, a point, an exponent).
std::size_t skip_number(const std::string& s, std::size_t i) {
  while (i < s.size() && (is_digit(s[i]) || s[i] == '.')) ++i;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    if (j < s.size() && is_digit(s[j])) {
      while (j < s.size() && is_digit(s[j])) ++j;
      return j;
    }
  }
  return i;
}

}  // namespace

std::set<std::string> formula_names(const std::string& text) {
  std::set<std::string> names;
  std::size_t i = 0;
  while (i < text.size()) {
    if (starts_name(text[i])) {
      const std::size_t start = i;
      while (i < text.size() && inside_name(text[i])) ++i;
      names.insert(text.substr(start, i - start));
    } else if (is_digit(text[i]) ||
               (text[i] == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      i = skip_number(text, i);
    } else {
      ++i;
    }
  }
  return names;
}

std::set<std::string> function_names(const FunctionSpec& spec) {
  if (!spec.table_a.empty()) return {};
  return formula_names(spec.formula);
}

}  // namespace yieldtrack::identify_detail
