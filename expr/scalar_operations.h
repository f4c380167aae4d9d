// The double value of one operation (the semantics stated in
// <yieldtrack/expr/expression.h>): the tape's instructions and the folding of
// constant subtrees both use it, so a folded constant is the double the tape
// would compute.
#pragma once

#include <algorithm>
#include <cmath>

#include <yieldtrack/expr/expression.h>

namespace yieldtrack::scalar {

inline double truth(bool b) { return b ? 1.0 : 0.0; }

[[gnu::always_inline]] inline double apply(Operation op, double a, double b, double c) {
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
      return b == 2 ? a * a : std::pow(a, b);
    case Operation::kLess:
      return truth(a < b);
    case Operation::kLessEqual:
      return truth(a <= b);
    case Operation::kGreater:
      return truth(a > b);
    case Operation::kGreaterEqual:
      return truth(a >= b);
    case Operation::kEqual:
      return truth(a == b);
    case Operation::kNotEqual:
      return truth(a != b);
    case Operation::kAnd:
      return truth(a != 0 && b != 0);
    case Operation::kOr:
      return truth(a != 0 || b != 0);
    case Operation::kIf:
      return a != 0 ? b : c;
    case Operation::kSin:
      return std::sin(a);
    case Operation::kCos:
      return std::cos(a);
    case Operation::kTan:
      return std::tan(a);
    case Operation::kAsin:
      return std::asin(a);
    case Operation::kAcos:
      return std::acos(a);
    case Operation::kAtan:
      return std::atan(a);
    case Operation::kSinh:
      return std::sinh(a);
    case Operation::kCosh:
      return std::cosh(a);
    case Operation::kTanh:
      return std::tanh(a);
    case Operation::kAsinh:
      return std::asinh(a);
    case Operation::kAcosh:
      return std::acosh(a);
    case Operation::kAtanh:
      return std::atanh(a);
    case Operation::kExp:
      return std::exp(a);
    case Operation::kLog:
      return std::log(a);
    case Operation::kLog2:
      return std::log2(a);
    case Operation::kLog10:
      return std::log10(a);
    case Operation::kSqrt:
      return std::sqrt(a);
    case Operation::kAbs:
      return std::fabs(a);
    case Operation::kSign:
      return a < 0 ? -1.0 : (a > 0 ? 1.0 : 0.0);
    case Operation::kRint:
      return std::floor(a + 0.5);
    case Operation::kMin:
      return b < a ? b : a;
    case Operation::kMax:
      return a < b ? b : a;
    case Operation::kAtan2:
      return std::atan2(a, b);
    default:
      return a;  // leaves hold their value already
  }
}

}  // namespace yieldtrack::scalar
