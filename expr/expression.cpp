// Expression: construction, the double evaluation and the structure queries
// (<yieldtrack/expr/expression.h>).
#include <algorithm>
#include <array>
#include <stdexcept>

#include "expr/expression_data.h"
#include <yieldtrack/expr/expression.h>

namespace yieldtrack {

namespace {

struct OperationInfo {
  const char* name;
  int arity;
};

constexpr std::array<OperationInfo, static_cast<std::size_t>(Operation::kCount)> kOperations{{
    {"number", 0}, {"constant", 0}, {"variable", 0}, {"-", 1},     {"+", 2},     {"-", 2},
    {"*", 2},      {"/", 2},        {"^", 2},        {"<", 2},     {"<=", 2},    {">", 2},
    {">=", 2},     {"==", 2},       {"!=", 2},       {"&&", 2},    {"||", 2},    {"?:", 3},
    {"sin", 1},    {"cos", 1},      {"tan", 1},      {"asin", 1},  {"acos", 1},  {"atan", 1},
    {"sinh", 1},   {"cosh", 1},     {"tanh", 1},     {"asinh", 1}, {"acosh", 1}, {"atanh", 1},
    {"exp", 1},    {"log", 1},      {"log2", 1},     {"log10", 1}, {"sqrt", 1},  {"abs", 1},
    {"sign", 1},   {"rint", 1},     {"min", 2},      {"max", 2},   {"atan2", 2},
}};

bool is_nonsmooth(Operation op) {
  switch (op) {
    case Operation::kAbs:
    case Operation::kSign:
    case Operation::kRint:
    case Operation::kMin:
    case Operation::kMax:
    case Operation::kLess:
    case Operation::kLessEqual:
    case Operation::kGreater:
    case Operation::kGreaterEqual:
    case Operation::kEqual:
    case Operation::kNotEqual:
    case Operation::kAnd:
    case Operation::kOr:
    case Operation::kIf:
      return true;
    default:
      return false;
  }
}

void check_nodes(const std::vector<ExpressionNode>& nodes, int root, std::size_t constants) {
  if (root < 0 || static_cast<std::size_t>(root) >= nodes.size())
    throw std::invalid_argument("Expression: the root is not a node");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ExpressionNode& n = nodes[i];
    if (n.op >= Operation::kCount) throw std::invalid_argument("Expression: unknown operation");
    const int arity = operation_arity(n.op);
    for (int k = 0; k < 3; ++k) {
      const bool wanted = k < arity;
      if (wanted != (n.arg[k] >= 0) || n.arg[k] >= static_cast<int>(i))
        throw std::invalid_argument("Expression: node " + std::to_string(i) + " (" +
                                    operation_name(n.op) + ") has a wrong argument");
    }
    if (n.op == Operation::kConstant &&
        (n.constant < 0 || n.constant >= static_cast<int>(constants)))
      throw std::invalid_argument("Expression: node " + std::to_string(i) + " names no constant");
  }
}

std::vector<int> reachable(const std::vector<ExpressionNode>& nodes, int root) {
  std::vector<char> used(nodes.size(), 0);
  used[root] = 1;
  for (int i = root; i >= 0; --i)
    if (used[i])
      for (const int a : nodes[i].arg)
        if (a >= 0) used[a] = 1;
  std::vector<int> order;
  for (int i = 0; i <= root; ++i)
    if (used[i]) order.push_back(i);
  return order;
}

}  // namespace

const char* operation_name(Operation op) { return kOperations[static_cast<std::size_t>(op)].name; }

int operation_arity(Operation op) { return kOperations[static_cast<std::size_t>(op)].arity; }

Expression::Expression(std::vector<ExpressionNode> nodes, int root, std::string variable,
                       std::vector<std::string> constant_names, std::vector<double> constant_values,
                       std::string text) {
  if (constant_names.size() != constant_values.size())
    throw std::invalid_argument("Expression: as many constant values as names are needed");
  check_nodes(nodes, root, constant_names.size());
  auto data = std::make_shared<Data>();
  data->order = reachable(nodes, root);
  data->tape = Tape(nodes, data->order, constant_values, root);
  data->nodes = std::move(nodes);
  data->root = root;
  data->variable = std::move(variable);
  data->constant_names = std::move(constant_names);
  data->constant_values = std::move(constant_values);
  data->text = std::move(text);
  data_ = std::move(data);
}

Expression Expression::with_constants(const std::map<std::string, double>& values) const {
  std::vector<double> constants = data_->constant_values;
  for (std::size_t i = 0; i < constants.size(); ++i)
    if (const auto it = values.find(data_->constant_names[i]); it != values.end())
      constants[i] = it->second;
  return Expression(data_->nodes, data_->root, data_->variable, data_->constant_names,
                    std::move(constants), data_->text);
}

double Expression::operator()(double x) const { return data_->tape(x); }

void Expression::evaluate(std::span<const double> x, std::span<double> values) const {
  data_->tape.evaluate(x, values);
}

bool Expression::uses_variable() const {
  return std::any_of(data_->order.begin(), data_->order.end(),
                     [&](int i) { return data_->nodes[i].op == Operation::kVariable; });
}

std::vector<std::string> Expression::used_constants() const {
  std::vector<std::string> names;
  for (const int i : data_->order)
    if (data_->nodes[i].op == Operation::kConstant)
      names.push_back(data_->constant_names[data_->nodes[i].constant]);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<int> Expression::nonsmooth_nodes() const {
  std::vector<int> found;
  for (const int i : data_->order)
    if (is_nonsmooth(data_->nodes[i].op)) found.push_back(i);
  return found;
}

const std::string& Expression::text() const { return data_->text; }
const std::string& Expression::variable() const { return data_->variable; }
const std::vector<std::string>& Expression::constant_names() const { return data_->constant_names; }
const std::vector<double>& Expression::constant_values() const { return data_->constant_values; }
std::span<const ExpressionNode> Expression::nodes() const { return data_->nodes; }
int Expression::root() const { return data_->root; }

}  // namespace yieldtrack
