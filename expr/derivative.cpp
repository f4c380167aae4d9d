// Expression::derivative: symbolic forward differentiation into a new tree
// that shares the original nodes (a derivative rule refers to its node's
// value, e.g. (exp u)' = exp(u) u' uses the node exp(u) itself). A derivative
// that is identically 0 is no node at all, so that products and sums with it
// vanish: d/da of k0 * a is k0, not 0 * a + k0 * 1.
#include <cmath>
#include <numbers>
#include <vector>

#include "expr/expression_data.h"
#include <yieldtrack/expr/expression.h>

namespace yieldtrack {

namespace {

constexpr int kZero = -1;  // a derivative that is identically 0

class DerivativeBuilder {
 public:
  DerivativeBuilder(std::vector<ExpressionNode> nodes) : nodes_(std::move(nodes)) {}

  int number(double v) {
    ExpressionNode n;
    n.op = Operation::kNumber;
    n.value = v;
    n.enclosure = Interval::point(v);
    return push(n);
  }
  int node(Operation op, int a, int b = -1, int c = -1) { return append_node(nodes_, op, a, b, c); }
  bool is_number(int i, double v) const {
    return i >= 0 && nodes_[i].op == Operation::kNumber && nodes_[i].enclosure.is_point() &&
           nodes_[i].value == v;
  }
  // Products and sums where a factor or term is 0 or 1 (kZero: identically 0).
  int times(int a, int b) {
    if (a == kZero || b == kZero) return kZero;
    if (is_number(a, 1)) return b;
    if (is_number(b, 1)) return a;
    return node(Operation::kMultiply, a, b);
  }
  int plus(int a, int b) {
    if (a == kZero) return b;
    if (b == kZero) return a;
    return node(Operation::kAdd, a, b);
  }
  int minus(int a, int b) {
    if (b == kZero) return a;
    if (a == kZero) return node(Operation::kNegate, b);
    return node(Operation::kSubtract, a, b);
  }
  int over(int a, int b) { return a == kZero ? kZero : node(Operation::kDivide, a, b); }
  int negate(int a) { return a == kZero ? kZero : node(Operation::kNegate, a); }
  int square(int a) { return node(Operation::kMultiply, a, a); }

  std::vector<ExpressionNode> take() { return std::move(nodes_); }
  const ExpressionNode& at(int i) const { return nodes_[i]; }

 private:
  int push(const ExpressionNode& n) { return append_node(nodes_, n); }
  std::vector<ExpressionNode> nodes_;
};

// The derivative of node i, given those of its arguments (da, db, dc).
int rule(DerivativeBuilder& d, int i, int da, int db, int dc) {
  const ExpressionNode n = d.at(i);
  const int a = n.arg[0], b = n.arg[1];
  switch (n.op) {
    case Operation::kNegate:
      return d.negate(da);
    case Operation::kAdd:
      return d.plus(da, db);
    case Operation::kSubtract:
      return d.minus(da, db);
    case Operation::kMultiply:
      return d.plus(d.times(da, b), d.times(a, db));
    case Operation::kDivide:  // (u' - (u / v) v') / v
      return d.over(d.minus(da, d.times(i, db)), b);
    case Operation::kPower: {
      // v u^(v - 1) u' + u^v log(u) v' (the second term only where v varies)
      int result = kZero;
      if (da != kZero) {
        const int exponent = d.node(Operation::kSubtract, b, d.number(1));
        result = d.times(d.times(b, d.node(Operation::kPower, a, exponent)), da);
      }
      if (db != kZero) result = d.plus(result, d.times(d.times(i, d.node(Operation::kLog, a)), db));
      return result;
    }
    case Operation::kIf:
      if (db == kZero && dc == kZero) return kZero;
      return d.node(Operation::kIf, a, db == kZero ? d.number(0) : db,
                    dc == kZero ? d.number(0) : dc);
    case Operation::kMin:  // v < u ? v' : u'
    case Operation::kMax:  // u < v ? v' : u'
      if (da == kZero && db == kZero) return kZero;
      return d.node(
          Operation::kIf,
          n.op == Operation::kMin ? d.node(Operation::kLess, b, a) : d.node(Operation::kLess, a, b),
          db == kZero ? d.number(0) : db, da == kZero ? d.number(0) : da);
    case Operation::kAtan2: {  // (x y' - y x') / (x^2 + y^2), atan2(y, x)
      if (da == kZero && db == kZero) return kZero;
      const int numerator = d.minus(d.times(b, da), d.times(a, db));
      return d.over(numerator, d.node(Operation::kAdd, d.square(a), d.square(b)));
    }
    default:
      break;
  }
  if (da == kZero) return kZero;  // the functions of one argument
  const auto one = [&] { return d.number(1); };
  switch (n.op) {
    case Operation::kSin:
      return d.times(d.node(Operation::kCos, a), da);
    case Operation::kCos:
      return d.negate(d.times(d.node(Operation::kSin, a), da));
    case Operation::kTan:
      return d.times(d.node(Operation::kAdd, one(), d.square(i)), da);
    case Operation::kAsin:
      return d.over(da, d.node(Operation::kSqrt, d.node(Operation::kSubtract, one(), d.square(a))));
    case Operation::kAcos:
      return d.negate(
          d.over(da, d.node(Operation::kSqrt, d.node(Operation::kSubtract, one(), d.square(a)))));
    case Operation::kAtan:
      return d.over(da, d.node(Operation::kAdd, one(), d.square(a)));
    case Operation::kSinh:
      return d.times(d.node(Operation::kCosh, a), da);
    case Operation::kCosh:
      return d.times(d.node(Operation::kSinh, a), da);
    case Operation::kTanh:
      return d.times(d.node(Operation::kSubtract, one(), d.square(i)), da);
    case Operation::kAsinh:
      return d.over(da, d.node(Operation::kSqrt, d.node(Operation::kAdd, d.square(a), one())));
    case Operation::kAcosh:  // 1 / sqrt((u - 1)(u + 1))
      return d.over(da, d.node(Operation::kSqrt,
                               d.node(Operation::kMultiply, d.node(Operation::kSubtract, a, one()),
                                      d.node(Operation::kAdd, a, one()))));
    case Operation::kAtanh:
      return d.over(da, d.node(Operation::kSubtract, one(), d.square(a)));
    case Operation::kExp:
      return d.times(i, da);
    case Operation::kLog:
      return d.over(da, a);
    case Operation::kLog2:
    case Operation::kLog10: {
      const int base = d.number(n.op == Operation::kLog2 ? 2 : 10);
      return d.over(da, d.node(Operation::kMultiply, a, d.node(Operation::kLog, base)));
    }
    case Operation::kSqrt:
      return d.over(da, d.node(Operation::kMultiply, d.number(2), i));
    case Operation::kAbs:
      return d.times(d.node(Operation::kSign, a), da);
    default:
      return kZero;  // sign, rint, comparisons, && and ||: piecewise constant
  }
}

}  // namespace

Expression Expression::derivative(const std::string& name) const {
  const Data& e = *data_;
  int target_constant = -1;
  for (std::size_t k = 0; k < e.constant_names.size(); ++k)
    if (e.constant_names[k] == name) target_constant = static_cast<int>(k);
  const bool in_variable = name == e.variable;
  DerivativeBuilder d(e.nodes);
  std::vector<int> derivative(e.nodes.size(), kZero);
  for (const int i : e.order) {
    const ExpressionNode& n = e.nodes[i];
    if (n.op == Operation::kVariable) {
      derivative[i] = in_variable ? d.number(1) : kZero;
    } else if (n.op == Operation::kConstant) {
      derivative[i] = n.constant == target_constant && target_constant >= 0 ? d.number(1) : kZero;
    } else if (n.op != Operation::kNumber) {
      const auto of = [&](int k) { return n.arg[k] >= 0 ? derivative[n.arg[k]] : kZero; };
      derivative[i] = rule(d, i, of(0), of(1), of(2));
    }
  }
  int root = derivative[e.root];
  if (root == kZero) root = d.number(0);
  return Expression(d.take(), root, e.variable, e.constant_names, e.constant_values,
                    "d/d" + name + " (" + e.text + ")");
}

}  // namespace yieldtrack
