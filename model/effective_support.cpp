// The effective support of a model: where exp(-int mu) max(|k|, |p|) has
// fallen below 1e-300 of its maximum for good (model/effective_support.h).
#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <optional>
#include <vector>

#include <yieldtrack/model/effective_support.h>
#include <yieldtrack/model/function_bounds.h>
#include <yieldtrack/model/number_text.h>

namespace yieldtrack {

namespace {

constexpr double kLogNegligible = -690.7755278982137;  // ln 1e-300

// int_0^c mu, piecewise between mu's breakpoints by adaptive Gauss-Kronrod.
class MortalityIntegral {
 public:
  MortalityIntegral(const AgeFunction& mortality, double age_max) : mortality_(mortality) {
    edges_.push_back(0.0);
    for (double b : mortality.breakpoints(0.0, age_max)) edges_.push_back(b);
    edges_.push_back(age_max);
    before_.push_back(0.0);
    for (std::size_t j = 0; j + 1 < edges_.size(); ++j)
      before_.push_back(before_.back() + piece(edges_[j], edges_[j + 1]));
  }

  double operator()(double c) const {
    const auto upper = std::upper_bound(edges_.begin(), edges_.end(), c);
    const std::size_t j = std::clamp<std::ptrdiff_t>(
        upper - edges_.begin() - 1, 0, static_cast<std::ptrdiff_t>(edges_.size()) - 2);
    return before_[j] + piece(edges_[j], c);
  }

  double total() const { return before_.back(); }

  // The least c in [0, A] with int_0^c mu >= target (target <= total()), to 1e-13 A.
  double age_reaching(double target) const {
    double lo = 0.0, hi = edges_.back();
    for (int i = 0; i < 200 && hi - lo > 1e-13 * edges_.back(); ++i) {
      const double mid = 0.5 * (lo + hi);
      ((*this)(mid) >= target ? hi : lo) = mid;
    }
    return hi;
  }

 private:
  double piece(double lo, double hi) const {
    if (!(hi > lo)) return 0.0;
    auto mu = [this](double a) { return mortality_(a); };
    return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(mu, lo, hi, 15, 1e-14);
  }

  const AgeFunction& mortality_;
  std::vector<double> edges_, before_;
};

// sup |f| on [from, to] from enclosures on cells that double in width from
// `first` (each halved up to 6 times while unbounded); nullopt when that
// does not bound it.
std::optional<double> enclosed_sup_abs(const AgeFunction& f, double from, double to, double first) {
  double sup = 0.0;
  std::vector<std::pair<std::pair<double, double>, int>> cells;
  for (double lo = from, width = first; lo < to; lo += width, width *= 2)
    cells.push_back({{lo, std::min(to, lo + width)}, 0});
  while (!cells.empty()) {
    const auto [cell, depth] = cells.back();
    cells.pop_back();
    const std::optional<Interval> e = f.enclose(cell.first, cell.second);
    if (!e) return std::nullopt;
    if (e->bounded()) {
      sup = std::max({sup, std::abs(e->lo), std::abs(e->hi)});
      continue;
    }
    if (depth == 6) return std::nullopt;
    const double mid = 0.5 * (cell.first + cell.second);
    cells.push_back({{cell.first, mid}, depth + 1});
    cells.push_back({{mid, cell.second}, depth + 1});
  }
  return sup;
}

// max |f| at 1025 equally spaced ages of [from, to] (a sampled value).
double sampled_sup_abs(const AgeFunction& f, double from, double to) {
  double sup = 0.0;
  for (int i = 0; i <= 1024; ++i) sup = std::max(sup, std::abs(f(from + (to - from) * i / 1024)));
  return sup;
}

// A lower bound of int_0^c mu: the sum of cell widths times the lower ends
// of mu's enclosures on 1024 cells; nullopt without enclosures.
std::optional<double> mortality_lower_sum(const AgeFunction& mortality, double c) {
  double sum = 0.0;
  for (int i = 0; i < 1024; ++i) {
    const double lo = c * i / 1024, hi = i == 1023 ? c : c * (i + 1) / 1024;
    const std::optional<Interval> e = mortality.enclose(lo, hi);
    if (!e || !e->defined || !std::isfinite(e->lo)) return std::nullopt;
    sum += (hi - lo) * e->lo;
  }
  return sum;
}

// ln max_{[0, c]} exp(-int_0^a mu) max(|k|, |p|) from values at 1025 ages,
// int_0^a mu by 10-point Gauss between consecutive ages; a value is at most
// the maximum.
double log_reference(const AgeFunction& mortality, const AgeFunction& k, const AgeFunction& p,
                     double c) {
  auto mu = [&](double a) { return mortality(a); };
  double best = -INFINITY, cumulative = 0.0, before = 0.0;
  for (int i = 0; i <= 1024; ++i) {
    const double a = c * i / 1024;
    if (i > 0) cumulative += boost::math::quadrature::gauss<double, 10>::integrate(mu, before, a);
    before = a;
    const double f = std::max(std::abs(k(a)), std::abs(p(a)));
    if (f > 0) best = std::max(best, std::log(f) - cumulative);
  }
  return best;
}

struct SupportTest {
  bool mortality_nonnegative = false;  // (i)
  double excess = 0;                   // ln left side of (ii) - ln right side (<= 0: holds)
  double log_ratio = 0;                // ln (S0(c) sup f / max S0 f)
  bool proven = false;
};

SupportTest test_support(const AgeFunction& mortality, const AgeFunction& k, const AgeFunction& p,
                         const MortalityIntegral& cumulative, double c, double age_max) {
  SupportTest t;
  const MinimumBound mu = bound_minimum(mortality, c, age_max);
  t.mortality_nonnegative = mu.nonnegative();
  const double first = std::max(c, 1e-3 * age_max) / 8;
  const std::optional<double> k_sup = enclosed_sup_abs(k, c, age_max, first);
  const std::optional<double> p_sup = enclosed_sup_abs(p, c, age_max, first);
  const std::optional<double> lower = mortality_lower_sum(mortality, c);
  t.proven = mu.proven && k_sup && p_sup && lower;
  const double sup = std::max(k_sup.value_or(sampled_sup_abs(k, c, age_max)),
                              p_sup.value_or(sampled_sup_abs(p, c, age_max)));
  const double m = t.proven ? std::min(*lower, cumulative(c)) : cumulative(c);
  // One e of margin on the sampled maximum and on S0's rounding.
  const double reference = log_reference(mortality, k, p, c) - 1.0;
  t.log_ratio = std::log(sup) - m - reference;
  t.excess = t.log_ratio - kLogNegligible;
  return t;
}

}  // namespace

std::string EffectiveSupport::summary() const {
  if (!truncated) return "the whole age axis [0, " + significant(age_max, 6) + "]";
  return "ages [0, " + significant(age_max, 10) + "] of the written [0, " +
         significant(written_age_max, 6) + "]: beyond " + significant(age_max, 10) +
         " exp(-int mu) max(|k|, |p|) stays below 1e-300 of its maximum (" +
         (proven ? "proven by enclosures" : "checked on values, not proven") + ")";
}

EffectiveSupport effective_support(const AgeFunction& mortality, const AgeFunction& birth_kernel,
                                   const AgeFunction& output_weight, double age_max,
                                   double dilution_min) {
  EffectiveSupport s;
  s.written_age_max = s.age_max = age_max;
  if (!(dilution_min >= 0) || !(age_max > 0) || !std::isfinite(age_max)) return s;
  const MortalityIntegral cumulative(mortality, age_max);
  double target = 10.0 - kLogNegligible;
  for (int attempt = 0; attempt < 8; ++attempt) {
    if (!(cumulative.total() >= target)) return s;  // NaN included: nothing truncated
    const double c = cumulative.age_reaching(target);
    if (!(c < age_max)) return s;
    const SupportTest t =
        test_support(mortality, birth_kernel, output_weight, cumulative, c, age_max);
    if (!t.mortality_nonnegative) return s;
    if (t.excess <= 0) {
      s.age_max = c;
      s.truncated = true;
      s.proven = t.proven;
      s.log_ratio = t.log_ratio;
      return s;
    }
    if (!std::isfinite(t.excess)) return s;
    target += t.excess + 1.0;
  }
  return s;
}

}  // namespace yieldtrack
