// AgeFunction: muparser formulas, piecewise linear tables and callables.
#include <muParser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "model/formula_enclosure.h"
#include "model/formula_parser.h"
#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

namespace {

// The names muparser met that are not constants, in its one pass over the
// text: the variable gets its slot (so the formula uses it), every other name
// a dummy slot so that parsing can continue and each undefined name is
// reported at once.
struct NamesMet {
  const std::string& variable;
  double* variable_slot;
  bool uses_variable = false;
  std::vector<std::string> undefined;
  std::deque<double> slots;
};

double* slot_for_name(const char* name, void* user_data) {
  auto* met = static_cast<NamesMet*>(user_data);
  if (name == met->variable) {
    met->uses_variable = true;
    return met->variable_slot;
  }
  met->undefined.emplace_back(name);
  met->slots.push_back(0.0);
  return &met->slots.back();
}

std::string parser_message(const mu::Parser::exception_type& error) {
  std::string message = error.GetMsg();
  if (message.find("position") == std::string::npos && error.GetPos() >= 0)
    message += " (at position " + std::to_string(error.GetPos()) + ")";
  return message;
}

std::string known_names(const Constants& constants, const std::string& variable) {
  std::string known = variable + ", pi";
  for (const auto& [name, value] : constants) known += ", " + name;
  return known;
}

}  // namespace

struct AgeFunction::Impl {
  enum class Kind { kFormula, kTable, kConstant, kCallable } kind = Kind::kConstant;
  // Formula: its source only. Each thread evaluates it with a parser of its
  // own (model/formula_parser.h), so nothing mutable is shared. Impl objects
  // are always made by make_shared (the parser cache relies on it).
  FormulaSource source;
  std::vector<double> x, y;  // table
  double value = 0.0;        // constant (also a formula that does not use the variable)
  std::function<double(double)> function;
  Enclosure enclosure;  // callable, optional
  std::vector<double> breakpoints;
  std::string description;
};

namespace {

bool blank(const std::string& text) {
  return text.find_first_not_of(" \t\n\r") == std::string::npos;
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\n\r");
  const auto last = text.find_last_not_of(" \t\n\r");
  return text.substr(first, last - first + 1);
}

// The value of a formula that is a plain number or a constant's name, found
// without building a parser (a closed loop builds dozens of such functions).
std::optional<double> literal_value(const std::string& expression, const Constants& constants) {
  const std::string text = trimmed(expression);
  if (text == "pi") return std::numbers::pi;
  if (auto it = constants.find(text); it != constants.end()) return it->second;
  if (text.find_first_not_of("0123456789.eE-") != std::string::npos) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

void check_constant_names(const Constants& constants, const std::string& variable,
                          const std::string& field) {
  for (const auto& [name, value] : constants)
    if (name == variable)
      throw InputError(field, name, "a constant may not be named like the variable " + variable);
}

// Parses the formula once, reporting syntax errors (with their position), all
// undefined names at once and evaluation errors as InputError; tells whether it
// uses the variable. The variable is left undefined until muparser meets it
// (its name factory then defines it), so the one parse that compiles the
// formula also answers that (muparser's GetUsedVar would parse it again).
std::unique_ptr<FormulaParser> validated_parser(const FormulaSource& source,
                                                const std::string& field, bool& uses_variable) {
  const std::string quoted = "\"" + source.expression + "\"";
  std::unique_ptr<FormulaParser> compiled = build_parser(source);
  NamesMet met{source.variable, &compiled->variable, false, {}, {}};
  try {
    compiled->parser.RemoveVar(source.variable);
    compiled->parser.SetVarFactory(slot_for_name, &met);
    compiled->eval(0.0);  // parses it all
  } catch (const mu::Parser::exception_type& error) {
    throw InputError(field, quoted, "the formula does not parse: " + parser_message(error));
  }
  if (!met.undefined.empty()) {
    std::string list;
    for (const auto& name : met.undefined) list += (list.empty() ? "'" : ", '") + name + "'";
    throw InputError(field, quoted,
                     "undefined name(s) " + list + "; known names are " +
                         known_names(source.constants, source.variable) +
                         " (define constants in \"constants\")");
  }
  compiled->parser.SetVarFactory(nullptr, nullptr);
  uses_variable = met.uses_variable;
  return compiled;
}

}  // namespace

AgeFunction::AgeFunction() : AgeFunction(constant(0.0)) {}

AgeFunction::AgeFunction(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

AgeFunction AgeFunction::formula(const std::string& expression, const Constants& constants,
                                 const std::string& field, const std::string& variable) {
  if (blank(expression))
    throw InputError(field, "\"" + expression + "\"", "a formula in " + variable + " is required");
  check_constant_names(constants, variable, field);
  auto impl = std::make_shared<Impl>();
  impl->description = expression;
  if (const std::optional<double> value = literal_value(expression, constants)) {
    impl->kind = Impl::Kind::kConstant;
    impl->value = *value;
    return AgeFunction(std::shared_ptr<const Impl>(std::move(impl)));
  }
  impl->source = {expression, constants, variable};
  bool uses_variable = false;
  std::unique_ptr<FormulaParser> compiled = validated_parser(impl->source, field, uses_variable);
  if (!uses_variable) {  // a constant expression
    impl->kind = Impl::Kind::kConstant;
    impl->value = compiled->parser.Eval();
    return AgeFunction(std::shared_ptr<const Impl>(std::move(impl)));
  }
  impl->kind = Impl::Kind::kFormula;
  std::shared_ptr<const Impl> shared(std::move(impl));
  adopt_thread_parser(shared, std::move(compiled));
  return AgeFunction(std::move(shared));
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
      return thread_parser(impl_, f.source).eval(x);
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
    case Impl::Kind::kFormula: {
      FormulaParser& parser = thread_parser(impl_, f.source);
      for (std::size_t i = 0; i < x.size(); ++i) values[i] = parser.eval(x[i]);
      return;
    }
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
      return enclose_formula(thread_parser(impl_, f.source), {from, to, true});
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

bool AgeFunction::is_table() const { return impl_->kind == Impl::Kind::kTable; }

const std::string& AgeFunction::description() const { return impl_->description; }

}  // namespace yieldtrack
