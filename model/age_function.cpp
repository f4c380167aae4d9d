// AgeFunction: muparser formulas, piecewise linear tables and callables.
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <sstream>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

namespace {

// Names muparser met that are neither the variable nor a constant. The
// factory gives each a dummy slot so that parsing can continue and every
// undefined name is reported at once.
struct UndefinedNames {
  std::vector<std::string> names;
  std::deque<double> slots;
};

double* collect_undefined(const char* name, void* user_data) {
  auto* undefined = static_cast<UndefinedNames*>(user_data);
  undefined->names.emplace_back(name);
  undefined->slots.push_back(0.0);
  return &undefined->slots.back();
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
  // Formula: the parser reads `variable` through a pointer to this slot.
  // muparser evaluation is not thread-safe; share an AgeFunction across
  // threads only by copying it per thread after rebuilding it.
  mu::Parser parser;
  mutable double variable = 0.0;
  std::vector<double> x, y;  // table
  double value = 0.0;        // constant
  std::function<double(double)> function;
  std::vector<double> breakpoints;
  std::string description;
};

AgeFunction::AgeFunction() : AgeFunction(constant(0.0)) {}

AgeFunction::AgeFunction(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

AgeFunction AgeFunction::formula(const std::string& expression, const Constants& constants,
                                 const std::string& field, const std::string& variable) {
  auto impl = std::make_shared<Impl>();
  impl->kind = Impl::Kind::kFormula;
  impl->description = expression;
  if (expression.find_first_not_of(" \t\n\r") == std::string::npos)
    throw InputError(field, "\"" + expression + "\"", "a formula in " + variable + " is required");
  UndefinedNames undefined;
  try {
    impl->parser.DefineVar(variable, &impl->variable);
    impl->parser.DefineConst("pi", std::numbers::pi);
    for (const auto& [name, value] : constants) {
      if (name == variable)
        throw InputError(field, name, "a constant may not be named like the variable " + variable);
      if (name != "pi") impl->parser.DefineConst(name, value);
    }
    impl->parser.SetVarFactory(collect_undefined, &undefined);
    impl->parser.SetExpr(expression);
    impl->parser.GetUsedVar();  // parses the whole expression
  } catch (const mu::Parser::exception_type& error) {
    throw InputError(field, "\"" + expression + "\"",
                     "the formula does not parse: " + parser_message(error));
  }
  if (!undefined.names.empty()) {
    std::string list;
    for (const auto& name : undefined.names) list += (list.empty() ? "'" : ", '") + name + "'";
    throw InputError(field, "\"" + expression + "\"",
                     "undefined name(s) " + list + "; known names are " +
                         known_names(constants, variable) + " (define constants in \"constants\")");
  }
  try {  // evaluation errors (e.g. division by zero checks) surface now, not later
    impl->variable = 0.0;
    impl->parser.Eval();
    impl->parser.SetVarFactory(nullptr, nullptr);
  } catch (const mu::Parser::exception_type& error) {
    throw InputError(field, "\"" + expression + "\"",
                     "the formula cannot be evaluated: " + parser_message(error));
  }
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
                                  std::vector<double> breakpoints) {
  auto impl = std::make_shared<Impl>();
  impl->kind = Impl::Kind::kCallable;
  impl->function = std::move(f);
  impl->description = std::move(description);
  std::sort(breakpoints.begin(), breakpoints.end());
  impl->breakpoints = std::move(breakpoints);
  return AgeFunction(std::shared_ptr<const Impl>(std::move(impl)));
}

double AgeFunction::operator()(double x) const {
  const Impl& f = *impl_;
  switch (f.kind) {
    case Impl::Kind::kFormula:
      f.variable = x;
      return f.parser.Eval();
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

const std::vector<double>& AgeFunction::breakpoints() const { return impl_->breakpoints; }

bool AgeFunction::is_table() const { return impl_->kind == Impl::Kind::kTable; }

const std::string& AgeFunction::description() const { return impl_->description; }

}  // namespace yieldtrack
