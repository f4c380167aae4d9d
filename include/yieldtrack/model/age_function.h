// A real function of one variable (age a, or time t) given by the user:
// a muparser formula with named constants, a table interpolated piecewise
// linearly, or a C++ callable. Used for mu(a), k(a), p(a), x0(a) and for
// time-dependent weights w(t) and formula references.
//
// Thread safety: immutable after construction; copies share only immutable
// data, and one instance may be evaluated from many threads at once (each
// thread evaluates or encloses a formula with a parser of its own). A
// callable is as thread-safe as the function (and enclosure) it wraps. A
// formula that does not use its variable (a number, a constant's name,
// "2*k0") is stored as its value.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <yieldtrack/model/interval.h>

namespace yieldtrack {

using Constants = std::map<std::string, double>;

class AgeFunction {
 public:
  AgeFunction();  // the zero function

  // A formula in `variable` (default "a"); `pi` and the given constants are
  // defined. Throws InputError(field, formula, "...") on a syntax error (with
  // its position) or an undefined name. `field` names the JSON path.
  static AgeFunction formula(const std::string& expression, const Constants& constants,
                             const std::string& field, const std::string& variable = "a");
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
  // operator(), with one look-up of the calling thread's parser for all).
  // Throws std::invalid_argument when the sizes differ.
  void evaluate(std::span<const double> x, std::span<double> values) const;
  std::vector<double> evaluate(std::span<const double> x) const;
  // An interval that contains f(x) for every x in [from, to] (from <= to),
  // proven: a formula by interval arithmetic (model/interval.h), a table by
  // its nodes (a linear piece lies between its ends), a constant exactly.
  // nullopt for a callable without enclosure: nothing bounds its values
  // between samples. Throws std::invalid_argument unless from <= to, both finite.
  std::optional<Interval> enclose(double from, double to) const;
  // Abscissae where the function (or its derivative) may jump: table nodes.
  // Quadratures put panel boundaries there.
  const std::vector<double>& breakpoints() const;
  bool is_table() const;
  const std::string& description() const;  // the formula text, "table(n points)", ...

 private:
  struct Impl;
  explicit AgeFunction(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

}  // namespace yieldtrack
