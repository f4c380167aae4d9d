// Concrete yield references (the interface is model/reference.h):
//   constant               y = c                                   (c > 0)
//   ramp                   y = y4 + y1 t                           (yref_ramp)
//   paper_periodic         y = y2 + y3 sin(omega t + sin omega t)  (yref_peri)
//   polynomial_transition  y = y0 + (yD - y0) sum_i g_i (t/tD)^{i+2}, g = (10, -15, 6),
//                          y = yD for t > tD                        (yref_tran)
//   formula                y(t), y'(t) given as formulas in t (model/formula_reference.h)
// Constructors check positivity where it can be decided from the parameters
// (InputError naming the parameter); a formula's positivity is checked by
// check_validity() (its enclosures prove y > 0 where they prove the class).
//
// Thread safety: every reference here is immutable after construction; safe to share between
// threads.
#pragma once

#include <string>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/formula_reference.h>
#include <yieldtrack/model/reference.h>

namespace yieldtrack {

class ConstantReference : public YieldReference {
 public:
  explicit ConstantReference(double value);
  double value(double t) const override;
  double derivative(double t) const override;
  ReferenceTail tail() const override { return {ReferenceTail::Kind::kConstantAfter, 0.0}; }
  std::optional<std::pair<double, double>> exact_log_derivative_range() const override;
  std::string type() const override { return "constant"; }

 private:
  double value_;
};

class RampReference : public YieldReference {
 public:
  RampReference(double offset, double slope);  // offset > 0, slope >= 0
  double value(double t) const override;
  double derivative(double t) const override;
  ReferenceTail tail() const override { return {ReferenceTail::Kind::kUnbounded, 0.0}; }
  // [0, slope/offset]: the ratio slope/(offset + slope t) decreases to 0.
  std::optional<std::pair<double, double>> exact_log_derivative_range() const override;
  std::string type() const override { return "ramp"; }

 private:
  double offset_, slope_;
};

class PaperPeriodicReference : public YieldReference {
 public:
  PaperPeriodicReference(double mean, double amplitude, double omega);  // mean > |amplitude|
  double value(double t) const override;
  double derivative(double t) const override;
  ReferenceTail tail() const override;  // periodic with period 2 pi / omega
  // From the tree of the formula mean + amplitude sin(omega t + sin(omega t))
  // (constants mean, amplitude, omega) and its derivative tree.
  std::shared_ptr<const LogDerivativeEnclosure> log_derivative_enclosure() const override {
    return enclosure_;
  }
  std::string type() const override { return "paper_periodic"; }

 private:
  double mean_, amplitude_, omega_;
  std::shared_ptr<const LogDerivativeEnclosure> enclosure_;
};

class PolynomialTransitionReference : public YieldReference {
 public:
  PolynomialTransitionReference(double from, double to, double duration);
  double value(double t) const override;
  double derivative(double t) const override;
  std::pair<double, double> value_and_log_derivative(double t) const override;
  ReferenceTail tail() const override { return {ReferenceTail::Kind::kConstantAfter, duration_}; }
  // inf and sup of v' = y'/y: 0 and the value at the interior roots of
  // y'' y - y'^2 (a polynomial of degree 8 in t/tD).
  std::optional<std::pair<double, double>> exact_log_derivative_range() const override;
  std::string type() const override { return "polynomial_transition"; }

 private:
  double from_, to_, duration_;
};

}  // namespace yieldtrack
