// The tape of an expression's double evaluation (expr/tape.h).
#include "expr/tape.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

#include "expr/scalar_operations.h"

namespace yieldtrack {

namespace {

constexpr std::size_t kBlock = 64;  // points per pass of an array evaluation

bool is_leaf(Operation op) {
  return op == Operation::kNumber || op == Operation::kConstant || op == Operation::kVariable;
}

}  // namespace

Tape::Tape(std::span<const ExpressionNode> nodes, std::span<const int> order,
           std::span<const double> constants, int root) {
  // Which nodes depend on the variable (those get instructions), and the folded values of
  // the others, computed by the same scalar operations as the tape.
  std::vector<char> varying(nodes.size(), 0);
  std::vector<double> folded(nodes.size(), 0.0);
  for (const int i : order) {
    const ExpressionNode& n = nodes[i];
    if (n.op == Operation::kVariable) {
      varying[i] = 1;
      continue;
    }
    if (n.op == Operation::kNumber) {
      folded[i] = n.value;
      continue;
    }
    if (n.op == Operation::kConstant) {
      folded[i] = constants[n.constant];
      continue;
    }
    double v[3] = {0, 0, 0};
    for (int k = 0; k < 3 && n.arg[k] >= 0; ++k) {
      varying[i] |= varying[n.arg[k]];
      v[k] = folded[n.arg[k]];
    }
    if (!varying[i]) folded[i] = scalar::apply(n.op, v[0], v[1], v[2]);
  }
  // Registers: the folded leaves the instructions read (and the variable) first, then one
  // per instruction.
  std::vector<std::uint32_t> reg(nodes.size(), UINT32_MAX);
  leaves_.push_back(0.0);  // register 0: the variable
  const auto leaf = [&](int i) {
    if (reg[i] != UINT32_MAX) return;
    if (nodes[i].op == Operation::kVariable) {
      reg[i] = variable_;
      return;
    }
    reg[i] = static_cast<std::uint32_t>(leaves_.size());
    leaves_.push_back(folded[i]);
  };
  // + - * / with one constant operand, and x^2, take the constant into the instruction.
  const auto immediate = [&](const ExpressionNode& n) {
    switch (n.op) {
      case Operation::kAdd:
      case Operation::kSubtract:
      case Operation::kMultiply:
      case Operation::kDivide:
        return varying[n.arg[0]] != varying[n.arg[1]];
      case Operation::kPower:
        return varying[n.arg[0]] && !varying[n.arg[1]] && folded[n.arg[1]] == 2;
      default:
        return false;
    }
  };
  for (const int i : order) {
    if (!varying[i] || is_leaf(nodes[i].op)) continue;
    for (int k = 0; k < 3 && nodes[i].arg[k] >= 0; ++k) {
      const int a = nodes[i].arg[k];
      if (nodes[a].op == Operation::kVariable || (!varying[a] && !immediate(nodes[i]))) leaf(a);
    }
  }
  if (!varying[root] || nodes[root].op == Operation::kVariable) leaf(root);
  const auto immediate_kind = [](Operation op, bool constant_left) {
    switch (op) {
      case Operation::kAdd:
        return Kind::kAddImmediate;
      case Operation::kSubtract:
        return constant_left ? Kind::kImmediateSubtract : Kind::kSubtractImmediate;
      case Operation::kMultiply:
        return Kind::kMultiplyImmediate;
      case Operation::kDivide:
        return constant_left ? Kind::kImmediateDivide : Kind::kDivideImmediate;
      default:
        return Kind::kSquare;
    }
  };
  std::uint32_t next = static_cast<std::uint32_t>(leaves_.size());
  for (const int i : order) {
    const ExpressionNode& n = nodes[i];
    if (!varying[i] || is_leaf(n.op)) continue;
    Step s{static_cast<std::uint8_t>(n.op), next, 0, 0, 0, 0.0};
    if (immediate(n)) {
      const bool left = !varying[n.arg[0]];  // the constant is the left operand
      s.a = s.b = s.c = reg[n.arg[left ? 1 : 0]];
      s.immediate = folded[n.arg[left ? 0 : 1]];
      s.kind = static_cast<std::uint8_t>(immediate_kind(n.op, left));
    } else {
      s.a = reg[n.arg[0]];
      s.b = n.arg[1] >= 0 ? reg[n.arg[1]] : s.a;
      s.c = n.arg[2] >= 0 ? reg[n.arg[2]] : s.a;
    }
    // The same instruction on the same registers (2*pi*a twice) is computed once.
    const auto same = std::find_if(steps_.begin(), steps_.end(), [&](const Step& t) {
      return t.kind == s.kind && t.a == s.a && t.b == s.b && t.c == s.c &&
             std::memcmp(&t.immediate, &s.immediate, sizeof(double)) == 0;
    });
    if (same != steps_.end()) {
      reg[i] = same->out;
      continue;
    }
    s.out = next;
    reg[i] = next++;
    steps_.push_back(s);
  }
  result_ = reg[root];
  registers_ = next;
}

double Tape::run_on_heap(double x) const {
  std::vector<double> r(registers_);
  return run(x, r.data());
}

// One block of at most kBlock points: r[register * kBlock + lane].
template <class Scratch>
void Tape::run_block(Scratch& r, std::span<const double> x, std::span<double> values) const {
  const std::size_t n = x.size();
  for (std::size_t k = 0; k < leaves_.size(); ++k) std::fill_n(&r[k * kBlock], n, leaves_[k]);
  std::copy(x.begin(), x.end(), &r[variable_ * kBlock]);
  for (const Step& s : steps_) {
    double* out = &r[s.out * kBlock];
    const double* a = &r[s.a * kBlock];
    const double* b = &r[s.b * kBlock];
    const double* c = &r[s.c * kBlock];
    const double k = s.immediate;
    switch (s.kind) {
      case static_cast<std::uint8_t>(Kind::kAddImmediate):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] + k;
        break;
      case static_cast<std::uint8_t>(Kind::kSubtractImmediate):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] - k;
        break;
      case static_cast<std::uint8_t>(Kind::kImmediateSubtract):
        for (std::size_t i = 0; i < n; ++i) out[i] = k - a[i];
        break;
      case static_cast<std::uint8_t>(Kind::kMultiplyImmediate):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * k;
        break;
      case static_cast<std::uint8_t>(Kind::kDivideImmediate):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] / k;
        break;
      case static_cast<std::uint8_t>(Kind::kImmediateDivide):
        for (std::size_t i = 0; i < n; ++i) out[i] = k / a[i];
        break;
      case static_cast<std::uint8_t>(Kind::kSquare):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * a[i];
        break;
      case static_cast<std::uint8_t>(Operation::kAdd):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] + b[i];
        break;
      case static_cast<std::uint8_t>(Operation::kSubtract):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] - b[i];
        break;
      case static_cast<std::uint8_t>(Operation::kMultiply):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * b[i];
        break;
      case static_cast<std::uint8_t>(Operation::kDivide):
        for (std::size_t i = 0; i < n; ++i) out[i] = a[i] / b[i];
        break;
      case static_cast<std::uint8_t>(Operation::kNegate):
        for (std::size_t i = 0; i < n; ++i) out[i] = -a[i];
        break;
      case static_cast<std::uint8_t>(Operation::kExp):
        for (std::size_t i = 0; i < n; ++i) out[i] = std::exp(a[i]);
        break;
      default:
        for (std::size_t i = 0; i < n; ++i)
          out[i] = scalar::apply(static_cast<Operation>(s.kind), a[i], b[i], c[i]);
    }
  }
  std::copy_n(&r[result_ * kBlock], n, values.begin());
}

void Tape::evaluate(std::span<const double> x, std::span<double> values) const {
  if (x.size() != values.size())
    throw std::invalid_argument("Expression::evaluate: " + std::to_string(x.size()) +
                                " abscissae but room for " + std::to_string(values.size()) +
                                " values");
  const auto blocks = [&](auto& r) {
    for (std::size_t first = 0; first < x.size(); first += kBlock) {
      const std::size_t n = std::min(kBlock, x.size() - first);
      run_block(r, x.subspan(first, n), values.subspan(first, n));
    }
  };
  if (registers_ <= Tape::kStackRegisters) {
    std::array<double, Tape::kStackRegisters * kBlock> r;
    blocks(r);
  } else {
    std::vector<double> r(static_cast<std::size_t>(registers_) * kBlock);
    blocks(r);
  }
}

}  // namespace yieldtrack
