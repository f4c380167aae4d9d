// The double evaluation of an expression: a flat tape of instructions on
// registers, compiled once from the reachable nodes. Leaves (numbers,
// constants, subtrees without the variable, folded by scalar::apply) get
// registers holding their values; every other node one register written by
// its instruction. Evaluation copies the leaves into scratch registers on the
// caller's stack (a heap block for very long formulas) and runs the tape:
// for an array, 64 points at a time, each instruction over all of them.
//
// Thread safety: immutable after construction; evaluation touches only its
// own scratch.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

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
  struct Step {
    Operation op;
    std::uint32_t out, a, b, c;
  };
  template <class Scratch>
  void run_block(Scratch& r, std::span<const double> x, std::span<double> values) const;

  std::vector<Step> steps_;
  std::vector<double> leaves_;  // the values of registers [0, leaves_.size())
  std::uint32_t variable_ = 0;  // the variable's register (a leaf)
  std::uint32_t result_ = 0;
  std::uint32_t registers_ = 1;
};

}  // namespace yieldtrack
