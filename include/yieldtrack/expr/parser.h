// The formula language's parser: text -> one expression tree
// (<yieldtrack/expr/expression.h>).
//
// Grammar, loosest binding first (all binary operators associate to the left
// but ^, which associates to the right; c ? u : v nests to the right):
//   formula    = or [ "?" formula ":" formula ]
//   or         = and { "||" and }
//   and        = comparison { "&&" comparison }
//   comparison = sum { ("<" | "<=" | ">" | ">=" | "==" | "!=") sum }
//   sum        = product { ("+" | "-") product }
//   product    = signed { ("*" | "/") signed }
//   signed     = [ "-" | "+" ] power            (one sign: -2^2 = -(2^2) = -4)
//   power      = primary [ "^" signed ]         (2^3^2 = 2^9, 2^-1 = 0.5)
//   primary    = number | name | function "(" formula { "," formula } ")" | "(" formula ")"
// A number is digits with an optional fraction and exponent (1, 0.5, .5, 2.,
// 1e-3); a name is a letter or _ followed by letters, digits and _. Names are
// the variable, `pi` and the given constants. Functions: sin cos tan asin
// acos atan sinh cosh tanh asinh acosh atanh exp log ln (both natural) log2
// log10 sqrt abs sign rint (one argument), atan2 (two), min max sum avg (one
// or more).
//
// Thread safety: a pure function.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <yieldtrack/expr/expression.h>

namespace yieldtrack {

// A syntax error: `column` (1-based) and `rule` ("col 7: expected ')'").
class ParseError : public std::runtime_error {
 public:
  ParseError(int column, const std::string& what_was_expected);
  int column() const { return column_; }

 private:
  int column_;
};

// Names that are neither the variable, `pi`, a constant nor a function, in
// order of appearance (each once).
class UndefinedNamesError : public std::runtime_error {
 public:
  explicit UndefinedNamesError(std::vector<std::string> names);
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
};

// The formula `text` in `variable` with `constants` (and pi) defined.
// Throws ParseError or UndefinedNamesError.
Expression parse_expression(const std::string& text, const std::string& variable,
                            const std::map<std::string, double>& constants);

// The names of the functions a formula may call, sorted.
std::vector<std::string> formula_function_names();

}  // namespace yieldtrack
