// What an Expression holds (private to expr/): the nodes, the reachable ones
// in evaluation order and the compiled tape.
#pragma once

#include <string>
#include <vector>

#include "expr/tape.h"
#include <yieldtrack/expr/expression.h>

namespace yieldtrack {

struct Expression::Data {
  std::vector<ExpressionNode> nodes;
  int root = 0;
  std::string variable;
  std::vector<std::string> constant_names;
  std::vector<double> constant_values;
  std::string text;
  std::vector<int> order;  // the nodes root depends on, ascending (arguments first)
  Tape tape;
};

// Appends `n` to `nodes` and returns its index (the parser and the
// derivative builder grow trees this way).
inline int append_node(std::vector<ExpressionNode>& nodes, const ExpressionNode& n) {
  nodes.push_back(n);
  return static_cast<int>(nodes.size()) - 1;
}

// Appends the node op(a, b, c) (-1: no argument) and returns its index.
inline int append_node(std::vector<ExpressionNode>& nodes, Operation op, int a, int b = -1,
                       int c = -1) {
  ExpressionNode n;
  n.op = op;
  n.arg[0] = a;
  n.arg[1] = b;
  n.arg[2] = c;
  return append_node(nodes, n);
}

}  // namespace yieldtrack
