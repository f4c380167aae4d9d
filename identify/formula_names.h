// The names a formula text mentions: every identifier token
// [A-Za-z_][A-Za-z0-9_]* outside numeric literals (1e-3, .5, 2E+4), which
// is how a formula refers to a constant, a variable or a function. Read from
// the text alone, so that it does not depend on the formula parser; a name
// that a formula mentions but that cancels ("0*m") still counts as used.
//
// Thread safety: pure functions; safe from any thread.
#pragma once

#include <set>
#include <string>

#include <yieldtrack/model/age_model.h>

namespace yieldtrack::identify_detail {

std::set<std::string> formula_names(const std::string& text);
// The names of a function spec (none for a table).
std::set<std::string> function_names(const FunctionSpec& spec);

}  // namespace yieldtrack::identify_detail
