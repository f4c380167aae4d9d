// The formula language keeps the meaning of the formulas written for muparser
// 2.3.3, the parser it replaced: tests/expr/data/muparser_values.tsv holds
// muparser's values (set up as yieldtrack used it: pi and the constants
// defined, the unary signs as infix operators), recorded while it was still
// linked, for every formula of the repository (examples, manual, Python
// module, tests: tests/expr/formula_corpus.h) and for 630 random formulas
// (those shorter than 90 characters among the first of tests/expr/
// formula_corpus.h's generator, seed 20261225) over the whole grammar
// without parentheses (for those muparser's
// optimizer was off: it folds 0.5 || 0 to 0 by a cast to int where its
// evaluation gives 1), each at four points or "error" where muparser rejects
// it. Columns: kind, variable, constants (name=hex,...), x (hex), value (hex
// or error), formula. Formulas written after muparser was removed (the
// identification examples') are appended with values computed independently,
// in Python's double arithmetic and its libm exp.
//
// Repository formulas must have muparser's values to 1 ulp (they use no
// function muparser computes wrongly), random ones to 1e-9 relative (they
// differ only where muparser's folding or x^3 = x*x*x rounds differently: a
// different precedence or associativity changes a value by far more), and
// both must be rejected where muparser rejected them. The list must still
// hold every formula users are shown (examples, manual, Python module).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/expr/formula_corpus.h"
#include <yieldtrack/expr/parser.h>

namespace yieldtrack {
namespace {

struct MuparserCase {
  bool repository;
  std::string variable;
  std::map<std::string, double> constants;
  double x;
  bool rejected;
  double value;
  std::string formula;
};

std::vector<std::string> split(const std::string& line, char by) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(line);
  while (std::getline(in, part, by)) parts.push_back(part);
  if (!line.empty() && line.back() == by) parts.emplace_back();
  return parts;
}

std::vector<MuparserCase> recorded_cases() {
  std::ifstream in(std::string(YIELDTRACK_SOURCE_DIR) + "/tests/expr/data/muparser_values.tsv");
  std::vector<MuparserCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line, '\t');
    if (f.size() < 6) continue;
    MuparserCase c;
    c.repository = f[0] == "repository";
    c.variable = f[1];
    if (f[2] != "-")
      for (const std::string& item : split(f[2], ',')) {
        const auto eq = item.find('=');
        c.constants[item.substr(0, eq)] = std::strtod(item.c_str() + eq + 1, nullptr);
      }
    c.x = std::strtod(f[3].c_str(), nullptr);
    c.rejected = f[4] == "error";
    c.value = c.rejected ? 0 : std::strtod(f[4].c_str(), nullptr);
    c.formula = f[5];
    for (std::size_t k = 6; k < f.size(); ++k) c.formula += "\t" + f[k];
    cases.push_back(c);
  }
  return cases;
}

double ulps_apart(double a, double b) {
  if (a == b) return 0;
  const double big = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) / (std::nextafter(big, INFINITY) - big);
}

bool agrees(double ours, const MuparserCase& c) {
  if (std::isnan(ours) && std::isnan(c.value)) return true;
  if (!std::isfinite(ours) || !std::isfinite(c.value)) return ours == c.value;
  if (c.repository) return ulps_apart(ours, c.value) <= 1;
  return std::abs(ours - c.value) <= 1e-9 * std::max(1.0, std::abs(c.value));
}

struct MuparserTally {
  int values = 0, rejected = 0, failed = 0;
  std::string first;
};

MuparserTally run(bool repository) {
  MuparserTally t;
  for (const MuparserCase& c : recorded_cases()) {
    if (c.repository != repository) continue;
    std::string outcome;
    bool ok;
    try {
      const double ours = parse_expression(c.formula, c.variable, c.constants)(c.x);
      ok = !c.rejected && agrees(ours, c);
      char text[120];
      std::snprintf(text, sizeof text, "%.17g, muparser %.17g", ours, c.value);
      outcome = c.rejected ? "accepted, muparser rejected it" : text;
      ++t.values;
    } catch (const std::runtime_error& e) {
      ok = c.rejected;
      outcome = std::string("rejected (") + e.what() + ")";
      ++t.rejected;
    }
    if (!ok && t.failed++ == 0)
      t.first = "\"" + c.formula + "\" at " + std::to_string(c.x) + ": " + outcome;
  }
  return t;
}

TEST(MuparserValues, RepositoryFormulasHaveMuparsersValuesToOneUlp) {
  const MuparserTally t = run(true);
  EXPECT_EQ(t.failed, 0) << t.first;
  EXPECT_GE(t.values, 250);
  EXPECT_GE(t.rejected, 5);  // the broken formulas of the error tests
}

TEST(MuparserValues, RandomFormulasHaveMuparsersPrecedenceAndAssociativity) {
  const MuparserTally t = run(false);
  EXPECT_EQ(t.failed, 0) << t.first;
  EXPECT_GE(t.values, 2400);
  EXPECT_GE(t.rejected, 20);
}

TEST(MuparserValues, EveryFormulaOfTheExamplesAndTheManualIsRecorded) {
  std::set<std::string> recorded;
  for (const MuparserCase& c : recorded_cases())
    if (c.repository) recorded.insert(c.formula);
  std::string missing;
  for (const std::string& f : corpus::repository_formulas(
           YIELDTRACK_SOURCE_DIR, {"examples", "docs", "python", "README.md"}))
    if (!recorded.count(f)) missing += " \"" + f + "\"";
  EXPECT_TRUE(missing.empty()) << "formulas without muparser's values (check their meaning by "
                                  "hand against the grammar in <yieldtrack/expr/parser.h>):"
                               << missing;
}

}  // namespace
}  // namespace yieldtrack
