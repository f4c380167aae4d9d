// The formula parser: recursive descent over the grammar in
// <yieldtrack/expr/parser.h>, building the nodes bottom-up (arguments first).
#include <mpfr.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <numbers>

#include "expr/expression_data.h"
#include "expr/mpfr_caches.h"
#include <yieldtrack/expr/parser.h>

namespace yieldtrack {

namespace {

struct FunctionName {
  const char* name;
  Operation op;
  int arity;  // -1: one or more (min, max, sum, avg)
};

// sum and avg have no operation of their own: sums (divided by the count).
constexpr Operation kSum = Operation::kAdd;

const FunctionName kFunctions[] = {
    {"sin", Operation::kSin, 1},
    {"cos", Operation::kCos, 1},
    {"tan", Operation::kTan, 1},
    {"asin", Operation::kAsin, 1},
    {"acos", Operation::kAcos, 1},
    {"atan", Operation::kAtan, 1},
    {"sinh", Operation::kSinh, 1},
    {"cosh", Operation::kCosh, 1},
    {"tanh", Operation::kTanh, 1},
    {"asinh", Operation::kAsinh, 1},
    {"acosh", Operation::kAcosh, 1},
    {"atanh", Operation::kAtanh, 1},
    {"exp", Operation::kExp, 1},
    {"log", Operation::kLog, 1},
    {"ln", Operation::kLog, 1},
    {"log2", Operation::kLog2, 1},
    {"log10", Operation::kLog10, 1},
    {"sqrt", Operation::kSqrt, 1},
    {"abs", Operation::kAbs, 1},
    {"sign", Operation::kSign, 1},
    {"rint", Operation::kRint, 1},
    {"atan2", Operation::kAtan2, 2},
    {"min", Operation::kMin, -1},
    {"max", Operation::kMax, -1},
    {"sum", kSum, -1},
    {"avg", Operation::kDivide, -1},
};

const FunctionName* find_function(const std::string& name) {
  for (const FunctionName& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

// The decimal number `text` rounded down and up to doubles (a point when exact).
Interval decimal_enclosure(const std::string& text) {
  expr_detail::free_mpfr_caches_at_thread_exit();
  MPFR_DECL_INIT(value, 53);
  mpfr_strtofr(value, text.c_str(), nullptr, 10, MPFR_RNDD);
  const double lo = mpfr_get_d(value, MPFR_RNDD);
  mpfr_strtofr(value, text.c_str(), nullptr, 10, MPFR_RNDU);
  return {lo, mpfr_get_d(value, MPFR_RNDU)};
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& variable,
         const std::map<std::string, double>& constants)
      : text_(text), variable_(variable) {
    for (const auto& [name, value] : constants) {
      if (name == "pi" || name == variable) continue;
      constant_index_[name] = static_cast<int>(constant_names_.size());
      constant_names_.push_back(name);
      constant_values_.push_back(value);
    }
  }

  Expression parse() {
    skip_space();
    if (at_end()) fail("expected a formula");
    const int root = formula();
    skip_space();
    if (!at_end()) fail("expected an operator or the end of the formula, found '" + rest() + "'");
    if (!undefined_.empty()) throw UndefinedNamesError(undefined_);
    return Expression(std::move(nodes_), root, variable_, constant_names_, constant_values_, text_);
  }

 private:
  // --- the grammar ---
  int formula() {
    const int condition = logical_or();
    if (!accept("?")) return condition;
    const int then_value = formula();
    expect(":");
    const int else_value = formula();
    return node(Operation::kIf, condition, then_value, else_value);
  }

  int logical_or() {
    int left = logical_and();
    while (accept("||")) left = node(Operation::kOr, left, logical_and());
    return left;
  }

  int logical_and() {
    int left = comparison();
    while (accept("&&")) left = node(Operation::kAnd, left, comparison());
    return left;
  }

  int comparison() {
    int left = sum();
    for (;;) {
      Operation op;
      if (accept("<="))
        op = Operation::kLessEqual;
      else if (accept(">="))
        op = Operation::kGreaterEqual;
      else if (accept("=="))
        op = Operation::kEqual;
      else if (accept("!="))
        op = Operation::kNotEqual;
      else if (accept("<"))
        op = Operation::kLess;
      else if (accept(">"))
        op = Operation::kGreater;
      else
        return left;
      left = node(op, left, sum());
    }
  }

  int sum() {
    int left = product();
    for (;;) {
      if (accept("+"))
        left = node(Operation::kAdd, left, product());
      else if (accept("-"))
        left = node(Operation::kSubtract, left, product());
      else
        return left;
    }
  }

  int product() {
    int left = signed_power();
    for (;;) {
      if (accept("*"))
        left = node(Operation::kMultiply, left, signed_power());
      else if (accept("/"))
        left = node(Operation::kDivide, left, signed_power());
      else
        return left;
    }
  }

  int signed_power() {
    if (accept("-")) return node(Operation::kNegate, power());
    accept("+");
    return power();
  }

  int power() {
    const int base = primary();
    if (!accept("^")) return base;
    return node(Operation::kPower, base, signed_power());
  }

  int primary() {
    skip_space();
    if (at_end()) fail("expected a number, a name or '('");
    const char c = text_[position_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    if (accept("(")) {
      const int inside = formula();
      expect(")");
      return inside;
    }
    fail("expected a number, a name or '(', found '" + rest() + "'");
  }

  int number() {
    const std::size_t start = position_;
    const auto digits = [&] {
      std::size_t n = 0;
      while (!at_end() && std::isdigit(static_cast<unsigned char>(text_[position_])))
        ++position_, ++n;
      return n;
    };
    std::size_t count = digits();
    if (!at_end() && text_[position_] == '.') {
      ++position_;
      count += digits();
    }
    if (count == 0) fail_at(start, "expected a number, found '" + rest_from(start) + "'");
    if (!at_end() && (text_[position_] == 'e' || text_[position_] == 'E')) {
      const std::size_t exponent = position_++;
      if (!at_end() && (text_[position_] == '+' || text_[position_] == '-')) ++position_;
      if (digits() == 0) fail_at(exponent, "expected the digits of an exponent");
    }
    const std::string literal = text_.substr(start, position_ - start);
    ExpressionNode n;
    n.op = Operation::kNumber;
    n.value = std::strtod(literal.c_str(), nullptr);
    n.enclosure = decimal_enclosure(literal);
    return push(n);
  }

  int name() {
    const std::size_t start = position_;
    while (!at_end() &&
           (std::isalnum(static_cast<unsigned char>(text_[position_])) || text_[position_] == '_'))
      ++position_;
    const std::string word = text_.substr(start, position_ - start);
    skip_space();
    const bool call = !at_end() && text_[position_] == '(';
    if (const FunctionName* f = find_function(word)) {
      if (!call) fail("expected '(' after the function " + word);
      return function(*f, start);
    }
    if (call)
      fail_at(start, "'" + word + "' is not a function (functions: " + function_list() + ")");
    return leaf(word);
  }

  int leaf(const std::string& word) {
    ExpressionNode n;
    if (word == variable_) {
      if (variable_node_ < 0) {
        n.op = Operation::kVariable;
        variable_node_ = push(n);
      }
      return variable_node_;
    }
    if (word == "pi") {
      n.op = Operation::kNumber;
      n.value = std::numbers::pi;
      expr_detail::free_mpfr_caches_at_thread_exit();
      MPFR_DECL_INIT(pi, 53);
      mpfr_const_pi(pi, MPFR_RNDD);
      const double lo = mpfr_get_d(pi, MPFR_RNDD);
      mpfr_const_pi(pi, MPFR_RNDU);
      n.enclosure = {lo, mpfr_get_d(pi, MPFR_RNDU)};
      return push(n);
    }
    const auto it = constant_index_.find(word);
    if (it != constant_index_.end()) {
      n.op = Operation::kConstant;
      n.constant = it->second;
      n.value = constant_values_[it->second];
      return push(n);
    }
    if (std::find(undefined_.begin(), undefined_.end(), word) == undefined_.end())
      undefined_.push_back(word);
    n.op = Operation::kNumber;  // a stand-in, so that parsing goes on
    return push(n);
  }

  int function(const FunctionName& f, std::size_t start) {
    expect("(");
    std::vector<int> args{formula()};
    while (accept(",")) args.push_back(formula());
    expect(")");
    const int given = static_cast<int>(args.size());
    if (f.arity > 0 && given != f.arity)
      fail_at(start, std::string(f.name) + " takes " + std::to_string(f.arity) + " argument" +
                         (f.arity == 1 ? "" : "s") + ", not " + std::to_string(given));
    if (f.arity > 0) return node(f.op, args[0], f.arity > 1 ? args[1] : -1);
    const Operation fold = f.op == Operation::kDivide ? kSum : f.op;  // avg: sum / n
    int result = args[0];
    for (std::size_t k = 1; k < args.size(); ++k) result = node(fold, result, args[k]);
    if (f.op != Operation::kDivide) return result;
    ExpressionNode count;
    count.op = Operation::kNumber;
    count.value = given;
    count.enclosure = Interval::point(given);
    return node(Operation::kDivide, result, push(count));
  }

  // --- tokens ---
  bool at_end() const { return position_ >= text_.size(); }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(text_[position_]))) ++position_;
  }
  // Takes `token` if it comes next (a single < or > not followed by =, a single + or - ...).
  bool accept(const std::string& token) {
    skip_space();
    if (text_.compare(position_, token.size(), token) != 0) return false;
    position_ += token.size();
    return true;
  }
  void expect(const std::string& token) {
    if (!accept(token)) fail("expected '" + token + "'");
  }
  std::string rest_from(std::size_t at) const {
    const std::string r = text_.substr(at, 12);
    return at + 12 < text_.size() ? r + "..." : r;
  }
  std::string rest() const { return rest_from(position_); }
  [[noreturn]] void fail(const std::string& message) const { fail_at(position_, message); }
  [[noreturn]] void fail_at(std::size_t at, const std::string& message) const {
    throw ParseError(static_cast<int>(at) + 1, message);
  }
  static std::string function_list() {
    std::string list;
    for (const std::string& f : formula_function_names()) list += (list.empty() ? "" : " ") + f;
    return list;
  }

  // --- nodes ---
  int push(const ExpressionNode& n) { return append_node(nodes_, n); }
  int node(Operation op, int a, int b = -1, int c = -1) { return append_node(nodes_, op, a, b, c); }

  const std::string& text_;
  const std::string& variable_;
  std::size_t position_ = 0;
  std::vector<ExpressionNode> nodes_;
  int variable_node_ = -1;
  std::map<std::string, int> constant_index_;
  std::vector<std::string> constant_names_;
  std::vector<double> constant_values_;
  std::vector<std::string> undefined_;
};

std::string undefined_message(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
  return "undefined name(s) " + list;
}

}  // namespace

ParseError::ParseError(int column, const std::string& what_was_expected)
    : std::runtime_error("col " + std::to_string(column) + ": " + what_was_expected),
      column_(column) {}

UndefinedNamesError::UndefinedNamesError(std::vector<std::string> names)
    : std::runtime_error(undefined_message(names)), names_(std::move(names)) {}

Expression parse_expression(const std::string& text, const std::string& variable,
                            const std::map<std::string, double>& constants) {
  return Parser(text, variable, constants).parse();
}

std::vector<std::string> formula_function_names() {
  std::vector<std::string> names;
  for (const FunctionName& f : kFunctions) names.emplace_back(f.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace yieldtrack
