// Enclosures of formulas: an interval F(X) that contains f(x) for every x in
// X, computed by running muparser's compiled bytecode (reverse Polish
// notation: values, the variable, operators, functions and if-then-else
// jumps) in interval arithmetic (<yieldtrack/model/interval.h>).
//
// A function token is known by its callback: the parser's own table of
// functions (GetFunDef) names it, and the name gives its interval version
// (muparser's asinh, acosh and atanh are the log formulas of those functions).
// The unary signs are yieldtrack's (define_sign_operators()), muparser's
// being internal to it. A token it does not know (a string function, an
// assignment) gives no enclosure rather than a wrong one.
//
// Thread safety: both functions touch only the parser passed in, which
// belongs to the calling thread (model/formula_parser.h).
#pragma once

#include <optional>

#include "model/formula_parser.h"
#include <yieldtrack/model/interval.h>

namespace yieldtrack {

// Replaces muparser's unary - and + by yieldtrack's (the same values).
void define_sign_operators(mu::Parser& parser);

// F(X) for the formula compiled in `compiled` (its variable read from
// compiled.variable), or nullopt when the bytecode holds a token without an
// interval version. Compiles the formula first if it was never evaluated.
std::optional<Interval> enclose_formula(FormulaParser& compiled, const Interval& x);

}  // namespace yieldtrack
