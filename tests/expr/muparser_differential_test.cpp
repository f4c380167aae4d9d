// The formula language against muparser 2.3.3, the parser it replaces, with
// yieldtrack's set-up of muparser (pi and the constants defined, unary signs
// as infix operators; for the random formulas its optimizer off, which folds
// 0.5 || 0 to 0 by casting to int where the evaluation gives 1): every formula of the repository
// and 3000 seeded random formulas are accepted or rejected alike and have the same values at four
// points (repository formulas to 1 ulp, random ones to 1e-9 relative: they
// differ only where muparser's constant folding or x^3 = x*x*x rounds
// differently; a different precedence changes values by far more). With
// YIELDTRACK_RECORD_MUPARSER=FILE set the cases and muparser's values are
// written to FILE (tests/expr/data/muparser_values.tsv).
#include <gtest/gtest.h>
#include <muParser.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "tests/expr/formula_corpus.h"
#include <yieldtrack/expr/parser.h>

namespace yieldtrack {
namespace {

double mu_minus(double v) { return -v; }
double mu_plus(double v) { return v; }

// The names of a formula that are not functions, pi or the variable: its constants.
std::map<std::string, double> constants_of(const std::string& text, const std::string& variable) {
  static const std::regex word(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::map<std::string, double> constants;
  const std::vector<std::string> functions = formula_function_names();
  double value = 0.7;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator();
       ++it) {
    const std::string w = it->str();
    if (w == variable || w == "pi" || std::count(functions.begin(), functions.end(), w)) continue;
    if (!constants.count(w)) constants[w] = value, value += 0.45;
  }
  return constants;
}

std::string variable_of(const std::string& text) {
  static const std::regex t(R"((^|[^A-Za-z0-9_])t([^A-Za-z0-9_(]|$))");
  return std::regex_search(text, t) ? "t" : "a";
}

// muparser's value, or nullopt when it rejects the formula.
std::optional<double> muparser_value(const std::string& text, const std::string& variable,
                                     const std::map<std::string, double>& constants, double x,
                                     bool optimizer) {
  try {
    mu::Parser parser;
    parser.EnableOptimizer(optimizer);
    parser.DefineInfixOprt("-", mu_minus);
    parser.DefineInfixOprt("+", mu_plus);
    parser.DefineVar(variable, &x);
    parser.DefineConst("pi", 3.141592653589793);
    for (const auto& [name, value] : constants) parser.DefineConst(name, value);
    parser.SetExpr(text);
    return parser.Eval();
  } catch (const mu::Parser::exception_type&) {
    return std::nullopt;
  }
}

std::optional<double> our_value(const std::string& text, const std::string& variable,
                                const std::map<std::string, double>& constants, double x) {
  try {
    return parse_expression(text, variable, constants)(x);
  } catch (const ParseError&) {
    return std::nullopt;
  } catch (const UndefinedNamesError&) {
    return std::nullopt;
  }
}

double ulps_apart(double a, double b) {
  if (a == b) return 0;
  return std::abs(a - b) / std::abs(std::nextafter(std::max(std::abs(a), std::abs(b)), INFINITY) -
                                    std::max(std::abs(a), std::abs(b)));
}

bool same(double ours, double theirs, bool repository) {
  if (std::isnan(ours) && std::isnan(theirs)) return true;
  if (!std::isfinite(ours) || !std::isfinite(theirs)) return ours == theirs;
  if (repository) return ulps_apart(ours, theirs) <= 1;
  return std::abs(ours - theirs) <= 1e-9 * std::max(1.0, std::abs(theirs));
}

constexpr double kPoints[] = {0.3, 0.9, 1.7, 2.5};

struct Tally {
  int cases = 0, values = 0, accepted = 0, failed = 0;
  std::string first;
};

void compare(const std::string& text, bool repository, Tally& tally, std::FILE* record) {
  const std::string variable = variable_of(text);
  const auto constants = constants_of(text, variable);
  ++tally.cases;
  for (const double x : kPoints) {
    const std::optional<double> theirs = muparser_value(text, variable, constants, x, repository);
    const std::optional<double> ours = our_value(text, variable, constants, x);
    if (record) {
      std::string names;
      for (const auto& [n, v] : constants) {
        char item[80];
        std::snprintf(item, sizeof item, "%s%s=%a", names.empty() ? "" : ",", n.c_str(), v);
        names += item;
      }
      char value[40] = "error";
      if (theirs) std::snprintf(value, sizeof value, "%a", *theirs);
      std::fprintf(record, "%s\t%s\t%s\t%a\t%s\t%s\n", repository ? "repository" : "random",
                   variable.c_str(), names.empty() ? "-" : names.c_str(), x, value, text.c_str());
    }
    ++tally.values;
    bool ok;
    if (!theirs || !ours) {
      ok = !theirs && !ours;
    } else {
      ++tally.accepted;
      ok = same(*ours, *theirs, repository);
    }
    if (!ok && tally.failed++ == 0) {
      char line[400];
      std::snprintf(line, sizeof line, "%s at %s = %g: ours %s %.17g, muparser %s %.17g",
                    text.c_str(), variable.c_str(), x, ours ? "" : "rejects", ours ? *ours : 0.0,
                    theirs ? "" : "rejects", theirs ? *theirs : 0.0);
      tally.first = line;
    }
    if (!theirs) break;  // a rejected formula once
  }
}

std::FILE* record_file() {
  const char* path = std::getenv("YIELDTRACK_RECORD_MUPARSER");
  return path ? std::fopen(path, "a") : nullptr;
}

TEST(MuparserDifferential, RepositoryFormulasHaveMuparsersValues) {
  const std::vector<std::string> formulas = corpus::repository_formulas(YIELDTRACK_SOURCE_DIR);
  Tally tally;
  std::FILE* record = record_file();
  for (const std::string& f : formulas) compare(f, true, tally, record);
  if (record) std::fclose(record);
  EXPECT_EQ(tally.failed, 0) << tally.failed << " of " << tally.values
                             << ", first: " << tally.first;
  EXPECT_GE(tally.cases, 60);
}

TEST(MuparserDifferential, RandomFormulasHaveMuparsersPrecedence) {
  corpus::RandomFormulas random(20261225);
  Tally tally;
  std::FILE* record = record_file();
  for (int i = 0; i < 3000; ++i) compare(random.next(), false, tally, record);
  if (record) std::fclose(record);
  EXPECT_EQ(tally.failed, 0) << tally.failed << " of " << tally.values
                             << ", first: " << tally.first;
  EXPECT_GE(tally.accepted, 4000);
}

}  // namespace
}  // namespace yieldtrack
