// Expression::enclose: the nodes evaluated in interval arithmetic
// (<yieldtrack/expr/interval.h>), in order, numbers by their enclosures, the
// constants by their values or the intervals given; c ? u : v is the branch
// the condition decides, or the hull of both.
#include <array>
#include <cmath>

#include "expr/expression_data.h"
#include <yieldtrack/expr/expression.h>

namespace yieldtrack {

namespace {

Interval condition(const Interval& c, const Interval& then_value, const Interval& else_value) {
  const bool surely_true = c.defined && !c.contains(0.0) && !std::isnan(c.lo) && !std::isnan(c.hi);
  const bool surely_false = c.defined && c.lo == 0 && c.hi == 0;
  if (surely_true) return then_value;
  if (surely_false) return else_value;
  const Interval h = hull(then_value, else_value);
  return {h.lo, h.hi, h.defined && c.defined};
}

Interval apply(Operation op, const Interval& a, const Interval& b, const Interval& c) {
  switch (op) {
    case Operation::kNegate:
      return -a;
    case Operation::kAdd:
      return a + b;
    case Operation::kSubtract:
      return a - b;
    case Operation::kMultiply:
      return a * b;
    case Operation::kDivide:
      return a / b;
    case Operation::kPower:
      return pow(a, b);
    case Operation::kLess:
      return compare(a, b, Comparison::less);
    case Operation::kLessEqual:
      return compare(a, b, Comparison::less_equal);
    case Operation::kGreater:
      return compare(a, b, Comparison::greater);
    case Operation::kGreaterEqual:
      return compare(a, b, Comparison::greater_equal);
    case Operation::kEqual:
      return compare(a, b, Comparison::equal);
    case Operation::kNotEqual:
      return compare(a, b, Comparison::not_equal);
    case Operation::kAnd:
      return logical_and(a, b);
    case Operation::kOr:
      return logical_or(a, b);
    case Operation::kIf:
      return condition(a, b, c);
    case Operation::kSin:
      return sin(a);
    case Operation::kCos:
      return cos(a);
    case Operation::kTan:
      return tan(a);
    case Operation::kAsin:
      return asin(a);
    case Operation::kAcos:
      return acos(a);
    case Operation::kAtan:
      return atan(a);
    case Operation::kSinh:
      return sinh(a);
    case Operation::kCosh:
      return cosh(a);
    case Operation::kTanh:
      return tanh(a);
    case Operation::kAsinh:
      return asinh(a);
    case Operation::kAcosh:
      return acosh(a);
    case Operation::kAtanh:
      return atanh(a);
    case Operation::kExp:
      return exp(a);
    case Operation::kLog:
      return log(a);
    case Operation::kLog2:
      return log2(a);
    case Operation::kLog10:
      return log10(a);
    case Operation::kSqrt:
      return sqrt(a);
    case Operation::kAbs:
      return abs(a);
    case Operation::kSign:
      return sign(a);
    case Operation::kRint:
      return rint(a);
    case Operation::kMin:
      return min(a, b);
    case Operation::kMax:
      return max(a, b);
    case Operation::kAtan2:
      return atan2(a, b);
    default:
      return Interval::entire();
  }
}

// The constants' intervals: their values, or the box's.
std::vector<Interval> constant_intervals(const std::vector<std::string>& names,
                                         const std::vector<double>& values,
                                         const ConstantIntervals& box) {
  std::vector<Interval> result;
  result.reserve(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = box.find(names[i]);
    result.push_back(it == box.end() ? Interval::point(values[i]) : it->second);
  }
  return result;
}

void enclose_into(const Expression& e, const std::vector<int>& order, const Interval& x,
                  const ConstantIntervals& box, Interval* v) {
  const std::vector<Interval> constants =
      box.empty() ? std::vector<Interval>{}
                  : constant_intervals(e.constant_names(), e.constant_values(), box);
  const std::span<const ExpressionNode> nodes = e.nodes();
  for (const int i : order) {
    const ExpressionNode& n = nodes[i];
    switch (n.op) {
      case Operation::kNumber:
        v[i] = n.enclosure;
        break;
      case Operation::kConstant:
        v[i] =
            box.empty() ? Interval::point(e.constant_values()[n.constant]) : constants[n.constant];
        break;
      case Operation::kVariable:
        v[i] = x;
        break;
      default: {
        const Interval& a = v[n.arg[0]];
        v[i] = apply(n.op, a, n.arg[1] >= 0 ? v[n.arg[1]] : a, n.arg[2] >= 0 ? v[n.arg[2]] : a);
      }
    }
  }
}

}  // namespace

Interval Expression::enclose(const Interval& x, const ConstantIntervals& constants) const {
  constexpr std::size_t kStackNodes = 128;
  if (data_->nodes.size() <= kStackNodes) {
    std::array<Interval, kStackNodes> v;
    enclose_into(*this, data_->order, x, constants, v.data());
    return v[data_->root];
  }
  return enclose_nodes(x, constants)[data_->root];
}

std::vector<Interval> Expression::enclose_nodes(const Interval& x,
                                                const ConstantIntervals& constants) const {
  std::vector<Interval> v(data_->nodes.size(), Interval::entire());
  enclose_into(*this, data_->order, x, constants, v.data());
  return v;
}

}  // namespace yieldtrack
