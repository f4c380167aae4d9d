// AgeFunction: formulas (one compiled expression tree each), piecewise
// linear tables and callables.
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <yieldtrack/expr/parser.h>
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack {

struct AgeFunction::Impl {
  enum class Kind { kFormula, kTable, kConstant, kCallable } kind = Kind::kConstant;
  std::optional<Expression> tree;  // formula
  std::vector<double> x, y;        // table
  double value = 0.0;              // constant
  std::function<double(double)> function;
  Enclosure enclosure;  // callable, optional
  std::vector<double> breakpoints;
  std::string description;
};

namespace {

bool blank(const std::string& text) {
  return text.find_first_not_of(" \t\n\r") == std::string::npos;
}

std::string known_names(const Constants& constants, const std::string& variable) {
  std::string known = variable + ", pi";
  for (const auto& [name, value] : constants) known += ", " + name;
  return known;
}

void check_constant_names(const Constants& constants, const std::string& variable,
                          const std::string& field) {
  for (const auto& [name, value] : constants)
    if (name == variable)
      throw InputError(field, name, "a constant may not be named like the variable " + variable);
}

// The formula's tree; syntax errors (column, what was expected) and all undefined names at
// once as InputError.
Expression parsed(const std::string& expression, const Constants& constants,
                  const std::string& field, const std::string& variable) {
  const std::string quoted = "\"" + expression + "\"";
  try {
    return parse_expression(expression, variable, constants);
  } catch (const ParseError& error) {
    throw InputError(field, quoted, error.what());
  } catch (const UndefinedNamesError& error) {
    throw InputError(field, quoted,
                     std::string(error.what()) + "; known names are " +
                         known_names(constants, variable) + " (define constants in \"constants\")");
  }
}

}  // namespace

AgeFunction::AgeFunction() : AgeFunction(constant(0.0)) {}

AgeFunction::AgeFunction(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

AgeFunction AgeFunction::formula(const std::string& expression, const Constants& constants,
                                 const std::string& field, const std::string& variable) {
  if (blank(expression))
    throw InputError(field, "\"" + expression + "\"", "a formula in " + variable + " is required");
  check_constant_names(constants, variable, field);
  return AgeFunction::expression(parsed(expression, constants, field, variable));
}

AgeFunction AgeFunction::expression(Expression tree) {
  auto impl = std::make_shared<Impl>();
  impl->kind = Impl::Kind::kFormula;
  impl->description = tree.text();
  impl->tree = std::move(tree);
  return AgeFunction(std::shared_ptr<const Impl>(std::move(impl)));
}

AgeFunction AgeFunction::table(std::vector<double> abscissae, std::vector<double> values,
                               const std::string& field) {
  if (abscissae.size() < 2)
    throw InputError(field + ".a", std::to_string(abscissae.size()) + " points",
                     "a table needs at least 2 points");
  if (abscissae.size() != values.size())
    throw InputError(
        field + ".value", std::to_string(values.size()) + " values",
        "a table needs as many values as abscissae (" + std::to_string(abscissae.size()) + ")");
  for (std::size_t i = 0; i < abscissae.size(); ++i) {
    if (!std::isfinite(abscissae[i]))
      throw InputError(field + ".a[" + std::to_string(i) + "]", format_number(abscissae[i]),
                       "must be a finite number");
    if (!std::isfinite(values[i]))
      throw InputError(field + ".value[" + std::to_string(i) + "]", format_number(values[i]),
                       "must be a finite number");
    if (i > 0 && !(abscissae[i] > abscissae[i - 1]))
      throw InputError(field + ".a[" + std::to_string(i) + "]", format_number(abscissae[i]),
                       "abscissae must be strictly increasing (previous " +
                           format_number(abscissae[i - 1]) + ")");
  }
  auto impl = std::make_shared<Impl>();
  impl->kind = Impl::Kind::kTable;
  impl->description = "table(" + std::to_string(abscissae.size()) + " points)";
  impl->breakpoints = abscissae;
  impl->x = std::move(abscissae);
  impl->y = std::move(values);
  return AgeFunction(std::shared_ptr<const Impl>(std::move(impl)));
}

AgeFunction AgeFunction::constant(double value) {
  auto impl = std::make_shared<Impl>();
  impl->kind = Impl::Kind::kConstant;
  impl->value = value;
  impl->description = format_number(value);
  return AgeFunction(std::shared_ptr<const Impl>(std::move(impl)));
}

AgeFunction AgeFunction::callable(std::function<double(double)> f, std::string description,
                                  std::vector<double> breakpoints, Enclosure enclosure) {
  auto impl = std::make_shared<Impl>();
  impl->kind = Impl::Kind::kCallable;
  impl->function = std::move(f);
  impl->enclosure = std::move(enclosure);
  impl->description = std::move(description);
  std::sort(breakpoints.begin(), breakpoints.end());
  impl->breakpoints = std::move(breakpoints);
  return AgeFunction(std::shared_ptr<const Impl>(std::move(impl)));
}

double AgeFunction::operator()(double x) const {
  const Impl& f = *impl_;
  switch (f.kind) {
    case Impl::Kind::kFormula:
      return (*f.tree)(x);
    case Impl::Kind::kTable: {
      if (x <= f.x.front()) return f.y.front();
      if (x >= f.x.back()) return f.y.back();
      auto upper = std::upper_bound(f.x.begin(), f.x.end(), x);
      std::size_t i = static_cast<std::size_t>(upper - f.x.begin());
      double t = (x - f.x[i - 1]) / (f.x[i] - f.x[i - 1]);
      return f.y[i - 1] + t * (f.y[i] - f.y[i - 1]);
    }
    case Impl::Kind::kConstant:
      return f.value;
    case Impl::Kind::kCallable:
      return f.function(x);
  }
  return 0.0;
}

void AgeFunction::evaluate(std::span<const double> x, std::span<double> values) const {
  if (x.size() != values.size())
    throw std::invalid_argument("AgeFunction::evaluate: " + std::to_string(x.size()) +
                                " abscissae but room for " + std::to_string(values.size()) +
                                " values");
  const Impl& f = *impl_;
  switch (f.kind) {
    case Impl::Kind::kFormula:
      f.tree->evaluate(x, values);
      return;
    case Impl::Kind::kConstant:
      std::fill(values.begin(), values.end(), f.value);
      return;
    default:
      for (std::size_t i = 0; i < x.size(); ++i) values[i] = (*this)(x[i]);
      return;
  }
}

std::vector<double> AgeFunction::evaluate(std::span<const double> x) const {
  std::vector<double> values(x.size());
  evaluate(x, values);
  return values;
}

namespace {

// The values of a table on [from, to]: those of the nodes inside and of the
// nodes around each end, the last node <= from and the first >= to
// (constant extrapolation outside the nodes).
Interval table_enclosure(const std::vector<double>& x, const std::vector<double>& y, double from,
                         double to) {
  const auto node_after = [&](auto it) { return static_cast<std::size_t>(it - x.begin()); };
  const std::size_t above_from = node_after(std::upper_bound(x.begin(), x.end(), from));
  const std::size_t first = above_from > 0 ? above_from - 1 : 0;
  const std::size_t last =
      std::min(node_after(std::lower_bound(x.begin(), x.end(), to)), x.size() - 1);
  const auto [lo, hi] = std::minmax_element(y.begin() + first, y.begin() + last + 1);
  return {*lo, *hi, true};
}

}  // namespace

std::optional<Interval> AgeFunction::enclose(double from, double to) const {
  if (!(from <= to) || !std::isfinite(from) || !std::isfinite(to))
    throw std::invalid_argument("AgeFunction::enclose: [from, to] = [" + format_number(from) +
                                ", " + format_number(to) + "] needs finite from <= to");
  const Impl& f = *impl_;
  switch (f.kind) {
    case Impl::Kind::kFormula:
      return f.tree->enclose({from, to});
    case Impl::Kind::kTable:
      return table_enclosure(f.x, f.y, from, to);
    case Impl::Kind::kConstant:
      return Interval::point(f.value);
    case Impl::Kind::kCallable:
      return f.enclosure ? f.enclosure(from, to) : std::nullopt;
  }
  return std::nullopt;
}

const std::vector<double>& AgeFunction::breakpoints() const { return impl_->breakpoints; }

std::vector<double> AgeFunction::breakpoints(double lo, double hi) const {
  std::vector<double> points;
  for (const double b : impl_->breakpoints)
    if (b > lo && b < hi) points.push_back(b);
  if (impl_->tree)
    for (const Breakpoint& b : impl_->tree->breakpoints(lo, hi).points) points.push_back(b.at);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

std::vector<Breakpoint> AgeFunction::jumps(double lo, double hi) const {
  std::vector<Breakpoint> found;
  if (impl_->tree)
    for (const Breakpoint& b : impl_->tree->breakpoints(lo, hi).points)
      if (b.jump) found.push_back(b);
  return found;
}

std::optional<AgeFunction> AgeFunction::derivative() const {
  if (impl_->tree) return expression(impl_->tree->derivative(impl_->tree->variable()));
  if (impl_->kind == Impl::Kind::kConstant) return constant(0.0);
  return std::nullopt;
}

const Expression* AgeFunction::tree() const { return impl_->tree ? &*impl_->tree : nullptr; }

bool AgeFunction::is_table() const { return impl_->kind == Impl::Kind::kTable; }

const std::string& AgeFunction::description() const { return impl_->description; }

}  // namespace yieldtrack
