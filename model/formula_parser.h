// Per-thread muparser instances for formula AgeFunctions. A muparser parser
// reads its variable through a pointer and keeps evaluation scratch inside
// itself, so one instance must never be used by two threads at once. Each
// thread therefore keeps its own parser per formula, built on first use from
// the formula's immutable source; copies of an AgeFunction share the source,
// never a parser of another thread.
//
// Thread safety: FormulaSource is immutable and safe to share; the parsers
// returned by thread_parser() belong to the calling thread only.
#pragma once

#include <muParser.h>

#include <map>
#include <memory>
#include <string>

namespace yieldtrack {

struct FormulaSource {
  std::string expression;
  std::map<std::string, double> constants;
  std::string variable;
};

// A parser compiled for one formula, with the slot it reads the variable from.
struct FormulaParser {
  mu::Parser parser;
  double variable = 0.0;
  double eval(double x) {
    variable = x;
    return parser.Eval();
  }
};

// Defines the variable, `pi` and the constants and sets the expression.
// Throws muparser's exception on a syntax error (reported at the first Eval).
std::unique_ptr<FormulaParser> build_parser(const FormulaSource& source);

// The calling thread's parser for the formula `owner` (built from `source` on
// first use). Parsers of destroyed formulas are released as the cache grows.
FormulaParser& thread_parser(const std::shared_ptr<const void>& owner, const FormulaSource& source);

// Hands a parser that was just built for `owner` to the calling thread's
// cache (so the thread that validated a formula does not build it twice).
void adopt_thread_parser(const std::shared_ptr<const void>& owner,
                         std::unique_ptr<FormulaParser> parser);

}  // namespace yieldtrack
