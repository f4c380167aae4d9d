// A real function of one variable (age a, or time t) given by the user:
// a formula with named constants (the formula language,
// <yieldtrack/expr/parser.h>), a table interpolated piecewise linearly, or a
// C++ callable. Used for mu(a), k(a), p(a), x0(a) and for time-dependent
// weights w(t) and formula references.
//
// A formula is one compiled expression tree (<yieldtrack/expr/expression.h>):
// its values are the tree's double evaluation, its enclosures the tree's
// interval evaluation, its derivative the tree's symbolic derivative, its
// breakpoints on [lo, hi] the switches of its non-smooth nodes there.
//
// Thread safety: immutable after construction; copies share only immutable
// data (a formula's compiled tree), and one instance may be evaluated,
// enclosed and differentiated from many threads at once. A callable is as
// thread-safe as the function (and enclosure) it wraps.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <yieldtrack/expr/expression.h>
#include <yieldtrack/expr/interval.h>

namespace yieldtrack {

using Constants = std::map<std::string, double>;

class AgeFunction {
 public:
  AgeFunction();  // the zero function

  // A formula in `variable` (default "a"); `pi` and the given constants are
  // defined. Throws InputError(field, formula, "col 7: expected ')'") on a
  // syntax error (its column and what was expected there) or
  // InputError(field, formula, "undefined name(s) ...; known names are ...")
  // listing every undefined name. `field` names the JSON path.
  static AgeFunction formula(const std::string& expression, const Constants& constants,
                             const std::string& field, const std::string& variable = "a");
  // A compiled expression (its variable is the function's).
  static AgeFunction expression(Expression tree);
  // A table: strictly increasing abscissae, same-length values, at least 2
  // points; piecewise linear in between, constant extrapolation outside.
  static AgeFunction table(std::vector<double> abscissae, std::vector<double> values,
                           const std::string& field);
  static AgeFunction constant(double value);
  // An interval containing the function on [from, to], or nullopt.
  using Enclosure = std::function<std::optional<Interval>(double from, double to)>;
  // A callable; with `enclosure` (which must contain f on every [from, to]
  // asked), its bounds are proven like a formula's.
  static AgeFunction callable(std::function<double(double)> f, std::string description,
                              std::vector<double> breakpoints = {}, Enclosure enclosure = {});

  double operator()(double x) const;
  // The function at each of `x` into `values` (the same numbers as
  // operator(); a formula over its tape, 64 points at a time).
  // Throws std::invalid_argument when the sizes differ.
  void evaluate(std::span<const double> x, std::span<double> values) const;
  std::vector<double> evaluate(std::span<const double> x) const;
  // An interval that contains f(x) for every x in [from, to] (from <= to),
  // proven: a formula by its tree's interval evaluation (MPFR-rounded
  // elementary functions, <yieldtrack/expr/interval.h>), a table by
  // its nodes (a linear piece lies between its ends), a constant exactly.
  // nullopt for a callable without enclosure: nothing bounds its values
  // between samples. Throws std::invalid_argument unless from <= to, both finite.
  std::optional<Interval> enclose(double from, double to) const;
  // Abscissae where the function (or its derivative) may jump that are known
  // without a domain: table nodes, a callable's breakpoints (a formula: none).
  const std::vector<double>& breakpoints() const;
  // Every such abscissa in (lo, hi), ascending: those above and a formula's
  // breakpoints there (Expression::breakpoints, located to 1e-12).
  // Quadratures put panel boundaries there.
  std::vector<double> breakpoints(double lo, double hi) const;
  // The breakpoints in (lo, hi) where the function is proven discontinuous (a
  // formula's jumps; tables and constants are continuous, callables unknown).
  std::vector<Breakpoint> jumps(double lo, double hi) const;
  // The derivative as a function of the same variable: a formula's symbolic
  // derivative tree (one-sided where it is not smooth), 0 for a constant;
  // nullopt for a table or a callable.
  std::optional<AgeFunction> derivative() const;
  // The compiled tree of a formula (nullptr otherwise): for interval
  // evaluations with constants as intervals and derivatives in constants.
  const Expression* tree() const;
  bool is_table() const;
  const std::string& description() const;  // the formula text, "table(n points)", ...

 private:
  struct Impl;
  explicit AgeFunction(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace yieldtrack
