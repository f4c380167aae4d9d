// A formula as one expression tree, parsed once (<yieldtrack/expr/parser.h>)
// and evaluated four ways from the same nodes:
//   (1) doubles: f(x) for one x or a whole array, by a flat tape compiled at
//       construction (constant subtrees folded in double arithmetic, the
//       scratch registers on the caller's stack);
//   (2) intervals: F(X) contains f(x) for every x in X (and every value of
//       the constants in the given intervals), by <yieldtrack/expr/interval.h>:
//       + - * / sqrt rounded outward exactly, the elementary functions by MPFR
//       rounded down and up, numbers as written enclosed (0.1 is the interval
//       of the doubles around one tenth), pi as [pi rounded down, up]; nothing
//       is folded before enclosing;
//   (3) derivatives: derivative(name) is a new tree for df/d(name), name the
//       variable or a constant, by symbolic rules; where f is not smooth it is
//       the one-sided (almost everywhere) derivative: abs' = sign(u) u', min
//       and max select the derivative of the selected argument, sign, rint,
//       comparisons and && || have derivative 0, c ? u : v gives c ? u' : v';
//   (4) structure: the variable and constants used, the non-smooth nodes
//       (abs, min, max, sign, rint, comparisons, && ||, ?:) and the
//       breakpoints on [lo, hi]: the points where one of them switches,
//       located by interval bisection to a width of `tolerance`, each a kink
//       (no jump) or a jump (f proven discontinuous there).
//
// Double values and what the intervals enclose: F(X) encloses the true
// function (the real-number value of the formula, with each function exact).
// A double value is that function computed in double precision with the
// C library's functions (std::exp, std::asinh, ...), each rounded within
// glibc's documented accuracy (1-3 ulps on x86-64, sqrt and + - * / exact to
// nearest); the rounding errors of a chain of operations add up as in any
// floating-point program. So f(x) lies in F([x, x]) but for those roundings.
//
// Semantics: a number literal is the decimal value as written; `^` is
// std::pow (x^2 is x*x, the same double); comparisons and && || give 0 or 1
// (a nonzero value, NaN included, is true); c ? u : v takes u when c != 0;
// sign(x) is -1, 0 or 1 (0 for NaN); rint(x) = floor(x + 0.5); min and max
// take the first of equal arguments, min(u, v) = v < u ? v : u; sum and avg
// add from the left.
//
// Thread safety: immutable after construction; one Expression (and copies of
// it, which share the nodes) may be evaluated, enclosed and differentiated
// from any number of threads at once.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <yieldtrack/expr/interval.h>

namespace yieldtrack {

enum class Operation : std::uint8_t {
  kNumber,
  kConstant,
  kVariable,
  kNegate,
  kAdd,
  kSubtract,
  kMultiply,
  kDivide,
  kPower,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kEqual,
  kNotEqual,
  kAnd,
  kOr,
  kIf,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kSinh,
  kCosh,
  kTanh,
  kAsinh,
  kAcosh,
  kAtanh,
  kExp,
  kLog,
  kLog2,
  kLog10,
  kSqrt,
  kAbs,
  kSign,
  kRint,
  kMin,
  kMax,
  kAtan2,
  kCount
};

// One node: an operation and up to three arguments (indices of earlier nodes:
// kIf is condition, then, else). A number keeps the nearest double and an
// interval around the value as written; a constant its index.
struct ExpressionNode {
  Operation op = Operation::kNumber;
  std::int32_t arg[3] = {-1, -1, -1};
  double value = 0;
  Interval enclosure;
  std::int32_t constant = -1;
};

// Interval values for named constants (an uncertainty box); constants not
// named keep their values; names the formula does not have are ignored.
using ConstantIntervals = std::map<std::string, Interval>;

struct Breakpoint {
  double at = 0;          // the middle of [lo, hi]
  double lo = 0, hi = 0;  // the switch lies in [lo, hi] (width <= tolerance)
  bool jump = false;      // proven discontinuous there; false: a kink (no jump found)
};

struct BreakpointOptions {
  double tolerance =
      1e-12;            // the width of the cell a breakpoint is located in, relative to max(1, |x|)
  int budget = 200000;  // interval evaluations at most
};

struct BreakpointSearch {
  std::vector<Breakpoint> points;  // ascending, strictly inside (lo, hi)
  bool complete = true;            // false: the budget ran out (points may be missing)
};

class Expression {
 public:
  // Nodes in an order where every argument comes before its node; `root`
  // is the formula's value. `constant_values[i]` belongs to
  // `constant_names[i]`. Throws std::invalid_argument for malformed nodes.
  Expression(std::vector<ExpressionNode> nodes, int root, std::string variable,
             std::vector<std::string> constant_names, std::vector<double> constant_values,
             std::string text);

  double operator()(double x) const;
  // f at each x into values; throws std::invalid_argument when the sizes differ.
  void evaluate(std::span<const double> x, std::span<double> values) const;
  // F(X) (see above); X a point gives the enclosure of f at that point.
  Interval enclose(const Interval& x, const ConstantIntervals& constants = {}) const;
  // The enclosure of every node on X, indexed like nodes() (root: enclose()).
  std::vector<Interval> enclose_nodes(const Interval& x,
                                      const ConstantIntervals& constants = {}) const;

  // The same tree with other values of some constants (a new tape; the
  // nodes are shared). Names the formula does not have are ignored.
  Expression with_constants(const std::map<std::string, double>& values) const;

  // df/d(name) for the variable or a constant (an unknown name gives 0).
  Expression derivative(const std::string& name) const;

  bool uses_variable() const;
  std::vector<std::string> used_constants() const;  // sorted
  // The reachable nodes where f may fail to be smooth (see above), ascending.
  std::vector<int> nonsmooth_nodes() const;
  BreakpointSearch breakpoints(double lo, double hi, const BreakpointOptions& options = {}) const;

  const std::string& text() const;
  const std::string& variable() const;
  const std::vector<std::string>& constant_names() const;
  const std::vector<double>& constant_values() const;
  std::span<const ExpressionNode> nodes() const;
  int root() const;

 private:
  struct Data;
  std::shared_ptr<const Data> data_;
};

// The name of an operation as written in a formula ("+", "sin", "?:").
const char* operation_name(Operation op);
// The number of arguments of an operation (0 for leaves).
int operation_arity(Operation op);

}  // namespace yieldtrack
