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

}  // namespace yieldtrack
