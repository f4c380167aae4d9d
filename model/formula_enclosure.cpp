// yieldtrack's formula functions and the interval run of muparser's bytecode
// (see formula_enclosure.h).
#include "model/formula_enclosure.h"

#include <muParserBytecode.h>

#include <cmath>
#include <string>
#include <vector>

namespace yieldtrack {

namespace {

// The unary signs, yieldtrack's own (muparser's are internal to it), so that
// their tokens are known; muparser's functions are found by name in the
// parser's own table (GetFunDef) and keep muparser's values.
double point_minus(double v) { return -v; }
double point_plus(double v) { return v; }

struct UnaryFunction {
  const char* name;
  Interval (*enclosure)(const Interval&);
};

// muparser's asinh, acosh and atanh are the log formulas of the functions;
// the true functions' enclosures contain them.
const UnaryFunction kUnary[] = {
    {"sin", sin},     {"cos", cos},     {"tan", tan},   {"asin", asin}, {"acos", acos},
    {"atan", atan},   {"sinh", sinh},   {"cosh", cosh}, {"tanh", tanh}, {"asinh", asinh},
    {"acosh", acosh}, {"atanh", atanh}, {"log", log},   {"ln", log},    {"log2", log2},
    {"log10", log10}, {"exp", exp},     {"sqrt", sqrt}, {"sign", sign}, {"rint", rint},
    {"abs", abs},
};

enum class Fold { sum, avg, min, max };
struct MultiFunction {
  const char* name;
  Fold fold;
};
const MultiFunction kMulti[] = {
    {"sum", Fold::sum}, {"avg", Fold::avg}, {"min", Fold::min}, {"max", Fold::max}};

// A function's address as muparser's callbacks hold it.
void* address(auto* f) { return reinterpret_cast<void*>(f); }

// The name under which the parser holds the function at `raw`, or "".
std::string name_of(const mu::Parser& parser, void* raw) {
  for (const auto& [name, callback] : parser.GetFunDef())
    if (callback.GetAddr() == raw) return name;
  return "";
}

Interval folded(Fold fold, const Interval* v, int n) {
  Interval r = v[0];
  for (int i = 1; i < n; ++i) {
    if (fold == Fold::min)
      r = min(r, v[i]);
    else if (fold == Fold::max)
      r = max(r, v[i]);
    else
      r = r + v[i];
  }
  return fold == Fold::avg ? r / Interval::point(n) : r;
}

// Runs the tokens [token, stop) on an interval stack; false at a token that
// has no interval version. Mirrors ParserBase::ParseCmdCodeBulk: a push goes
// to ++top; cmIF's offset leads to its cmELSE, cmELSE's to its cmENDIF.
class IntervalRun {
 public:
  IntervalRun(const mu::Parser& parser, const double* variable, const Interval& x)
      : parser_(parser), variable_(variable), x_(x) {}

  bool run(const mu::SToken* token, const mu::SToken* stop) {
    for (; token != stop && token->Cmd != mu::cmEND; ++token) {
      if (token->Cmd == mu::cmIF) {
        token = branch(token);
        if (!token) return false;
      } else if (token->Cmd == mu::cmELSE || token->Cmd == mu::cmENDIF) {
        continue;  // reached only as a branch's stop
      } else if (!step(*token)) {
        return false;
      }
    }
    return true;
  }

  // The formula's value: the top of the stack (nullopt if it is empty).
  std::optional<Interval> result() const {
    if (stack_.empty()) return std::nullopt;
    return stack_.back();
  }

 private:
  Interval pop() {
    Interval v = stack_.back();
    stack_.pop_back();
    return v;
  }

  // The if-then-else at `token`: the branch the condition decides, or the
  // hull of both; returns its cmENDIF (nullptr if a branch fails).
  const mu::SToken* branch(const mu::SToken* token) {
    const Interval condition = pop();
    const mu::SToken* otherwise = token + token->Oprt.offset;
    const mu::SToken* end = otherwise + otherwise->Oprt.offset;
    const bool surely_true = condition.defined && !condition.contains(0.0);
    const bool surely_false = condition.defined && condition.lo == 0 && condition.hi == 0;
    if (surely_true || surely_false)
      return (surely_true ? run(token + 1, otherwise) : run(otherwise + 1, end)) ? end : nullptr;
    std::vector<Interval> saved = stack_;
    if (!run(token + 1, otherwise)) return nullptr;
    const Interval then_value = pop();
    stack_ = std::move(saved);
    if (!run(otherwise + 1, end)) return nullptr;
    stack_.back() = hull(then_value, stack_.back());
    return end;
  }

  bool push_variable(const double* slot, const Interval& value) {
    if (slot != variable_) return false;  // not the formula's variable
    stack_.push_back(value);
    return true;
  }

  // The binary operators cmLE..cmLOR (muparser's codes 0..12, cmASSIGN excluded).
  bool binary(mu::ECmdCode command) {
    static constexpr Comparison kComparison[] = {// cmLE, cmGE, cmNEQ, cmEQ, cmLT, cmGT
                                                 Comparison::less_equal, Comparison::greater_equal,
                                                 Comparison::not_equal,  Comparison::equal,
                                                 Comparison::less,       Comparison::greater};
    const Interval y = pop(), x = pop();
    stack_.push_back(command <= mu::cmGT     ? compare(x, y, kComparison[command])
                     : command == mu::cmADD  ? x + y
                     : command == mu::cmSUB  ? x - y
                     : command == mu::cmMUL  ? x * y
                     : command == mu::cmDIV  ? x / y
                     : command == mu::cmPOW  ? pow(x, y)
                     : command == mu::cmLAND ? logical_and(x, y)
                                             : logical_or(x, y));
    return true;
  }

  bool function(const mu::SToken& token) {
    const int argc = token.Fun.argc;
    void* raw = address(token.Fun.cb._pRawFun);
    if (token.Fun.cb._pUserData != nullptr || stack_.empty()) return false;
    if (argc == 1 && raw == address(point_minus)) return stack_.back() = -stack_.back(), true;
    if (argc == 1 && raw == address(point_plus)) return true;
    const std::string name = name_of(parser_, raw);
    if (argc == 1) {
      for (const UnaryFunction& f : kUnary)
        if (name == f.name) return stack_.back() = f.enclosure(stack_.back()), true;
      return false;
    }
    if (argc == 2 && name == "atan2" && stack_.size() >= 2) {
      const Interval x = pop();
      stack_.back() = atan2(stack_.back(), x);
      return true;
    }
    for (const MultiFunction& f : kMulti) {
      if (argc >= 0 || name != f.name || static_cast<int>(stack_.size()) < -argc) continue;
      const std::size_t first = stack_.size() + argc;
      const Interval value = folded(f.fold, &stack_[first], -argc);
      stack_.resize(first);
      stack_.push_back(value);
      return true;
    }
    return false;
  }

  bool step(const mu::SToken& token) {
    switch (token.Cmd) {
      case mu::cmVAL:
        stack_.push_back(Interval::point(token.Val.data2));
        return true;
      case mu::cmVAR:
        return push_variable(token.Val.ptr, x_);
      case mu::cmVARPOW2:
      case mu::cmVARPOW3:
      case mu::cmVARPOW4:
        return push_variable(token.Val.ptr,
                             pow(x_, Interval::point(2 + (token.Cmd - mu::cmVARPOW2))));
      case mu::cmVARMUL:
        return push_variable(
            token.Val.ptr, x_ * Interval::point(token.Val.data) + Interval::point(token.Val.data2));
      case mu::cmFUNC:
        return function(token);
      default:
        if (token.Cmd > mu::cmLOR) return false;  // assignments, strings, bulk functions
        return stack_.size() >= 2 && binary(token.Cmd);
    }
  }

  const mu::Parser& parser_;
  const double* variable_;
  Interval x_;
  std::vector<Interval> stack_;
};

}  // namespace

void define_sign_operators(mu::Parser& parser) {
  parser.DefineInfixOprt("-", point_minus);
  parser.DefineInfixOprt("+", point_plus);
}

std::optional<Interval> enclose_formula(FormulaParser& compiled, const Interval& x) {
  const mu::ParserByteCode& code = compiled.parser.GetByteCode();
  if (code.GetSize() == 0) compiled.eval(x.lo);  // compiles it
  IntervalRun run(compiled.parser, &compiled.variable, x);
  return run.run(code.GetBase(), nullptr) ? run.result() : std::nullopt;
}

}  // namespace yieldtrack
