// The double evaluation of an expression: a flat tape of instructions on
// registers, compiled once from the reachable nodes. Leaves (numbers,
// constants, subtrees without the variable, folded by scalar::apply) get
// registers holding their values; every other node one register written by
// its instruction (+ - * / with a constant operand carry it in the
// instruction, x^2 is x * x). Evaluation copies the leaves into scratch registers on the
// caller's stack (a heap block for very long formulas) and runs the tape:
// for an array, 64 points at a time, each instruction over all of them.
//
// Thread safety: immutable after construction; evaluation touches only its
// own scratch.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "expr/scalar_operations.h"
#include <yieldtrack/expr/expression.h>

namespace yieldtrack {

class Tape {
 public:
  Tape() = default;
  // `order`: the reachable nodes, arguments first; `root` among them.
  Tape(std::span<const ExpressionNode> nodes, std::span<const int> order,
       std::span<const double> constants, int root);

  double operator()(double x) const;
  void evaluate(std::span<const double> x, std::span<double> values) const;

 private:
  // An operation, or one of + - * / with the constant `immediate` as an operand.
  enum class Kind : std::uint8_t {
    kAddImmediate = static_cast<std::uint8_t>(Operation::kCount),
    kSubtractImmediate,  // a - immediate
    kImmediateSubtract,  // immediate - a
    kMultiplyImmediate,
    kDivideImmediate,  // a / immediate
    kImmediateDivide,  // immediate / a
    kSquare,
  };
  struct Step {
    std::uint8_t kind;  // an Operation or a Kind
    std::uint32_t out, a, b, c;
    double immediate;
  };
  static constexpr std::uint32_t kStackRegisters = 48;  // on the stack: 48 (x 64 for arrays)
  static double step_value(const Step& s, const double* r);
  double run(double x, double* r) const;  // registers r
  double run_on_heap(double x) const;
  template <class Scratch>
  void run_block(Scratch& r, std::span<const double> x, std::span<double> values) const;

  std::vector<Step> steps_;
  std::vector<double> leaves_;                   // the values of registers [0, leaves_.size())
  static constexpr std::uint32_t variable_ = 0;  // the variable's register (a leaf)
  std::uint32_t result_ = 0;
  std::uint32_t registers_ = 1;
};

// The value of step s on registers r (one point).
[[gnu::always_inline]] inline double Tape::step_value(const Step& s, const double* r) {
  const double a = r[s.a];
  constexpr auto op = [](auto k) { return static_cast<std::uint8_t>(k); };
  switch (s.kind) {  // one dispatch for the common steps
    case op(Kind::kAddImmediate):
      return a + s.immediate;
    case op(Kind::kSubtractImmediate):
      return a - s.immediate;
    case op(Kind::kImmediateSubtract):
      return s.immediate - a;
    case op(Kind::kMultiplyImmediate):
      return a * s.immediate;
    case op(Kind::kDivideImmediate):
      return a / s.immediate;
    case op(Kind::kImmediateDivide):
      return s.immediate / a;
    case op(Kind::kSquare):
      return a * a;
    case op(Operation::kAdd):
      return a + r[s.b];
    case op(Operation::kSubtract):
      return a - r[s.b];
    case op(Operation::kMultiply):
      return a * r[s.b];
    case op(Operation::kDivide):
      return a / r[s.b];
    case op(Operation::kNegate):
      return -a;
    case op(Operation::kExp):
      return std::exp(a);
    case op(Operation::kSin):
      return std::sin(a);
    case op(Operation::kCos):
      return std::cos(a);
    default:
      return scalar::apply(static_cast<Operation>(s.kind), a, r[s.b], r[s.c]);
  }
}

[[gnu::always_inline]] inline double Tape::run(double x, double* r) const {
  const std::size_t leaves = leaves_.size();
  const double* leaf = leaves_.data();
  r[0] = x;                                                 // the variable's register
  for (std::size_t k = 1; k < leaves; ++k) r[k] = leaf[k];  // no call of memmove
  for (const Step& s : steps_) r[s.out] = step_value(s, r);
  return r[result_];
}

inline double Tape::operator()(double x) const {
  if (registers_ > kStackRegisters) [[unlikely]]
    return run_on_heap(x);
  double r[kStackRegisters];
  return run(x, r);
}

}  // namespace yieldtrack
