#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <yieldtrack/model/chebyshev_function.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {
namespace {

// One panel: nodes x_j, values f_j and barycentric weights w_j.
struct Panel {
  double lo = 0, hi = 0;
  std::vector<double> x, f, w;

  double operator()(double t) const {
    double numerator = 0, denominator = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double d = t - x[j];
      // At (or within rounding of) a node its value: w_j / d would overflow.
      if (std::abs(d) <= 4 * std::numeric_limits<double>::epsilon() * (hi - lo)) return f[j];
      numerator += w[j] * f[j] / d;
      denominator += w[j] / d;
    }
    return numerator / denominator;
  }
};

std::vector<double> chebyshev_points(double lo, double hi, int n) {
  std::vector<double> x(n + 1);
  for (int j = 0; j <= n; ++j) {
    x[j] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * std::cos(std::numbers::pi * j / n);
  }
  x.front() = hi;  // exact ends
  x.back() = lo;
  return x;
}

// Largest |c_k| among the last three Chebyshev coefficients of the interpolant.
double coefficient_tail(const std::vector<double>& f) {
  const int n = static_cast<int>(f.size()) - 1;
  double tail = 0;
  for (int k = n - 2; k <= n; ++k) {
    double c = 0;
    for (int j = 0; j <= n; ++j) {
      const double weight = (j == 0 || j == n) ? 0.5 : 1.0;
      c += weight * f[j] * std::cos(std::numbers::pi * k * j / n);
    }
    c *= (k == n ? 1.0 : 2.0) / n;
    tail = std::max(tail, std::abs(c));
  }
  return tail;
}

class Builder {
 public:
  Builder(const VectorisedSampler& sampler, const ChebyshevOptions& options,
          const std::string& field)
      : sampler_(sampler), options_(options), field_(field) {}

  std::vector<double> sample(const std::vector<double>& x) {
    std::vector<double> f = sampler_(x);
    ++summary.calls;
    summary.samples += static_cast<int>(x.size());
    if (f.size() != x.size()) {
      throw InputError(field_, std::to_string(f.size()) + " values",
                       "must return one value per abscissa (" + std::to_string(x.size()) + ")");
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!std::isfinite(f[i])) {
        throw InputError(field_, format_number(f[i]),
                         "must be finite (at " + format_number(x[i]) + ")");
      }
      scale_ = std::max(scale_, std::abs(f[i]));
    }
    return f;
  }

  // Appends the panels of [lo, hi], halving a panel that does not converge
  // while the panel budget lasts (so a kink is isolated by bisection).
  void build(double lo, double hi) {
    for (int n = 16;; n *= 2) {
      Panel p{lo, hi, chebyshev_points(lo, hi, n), {}, {}};
      p.f = sample(p.x);
      const double scale = std::max(scale_, 1e-300);
      const bool converged = coefficient_tail(p.f) <= options_.tolerance * scale;
      const bool last = 2 * n > options_.max_degree;
      if (converged || (last && splits_left_ <= 0)) {
        summary.converged = summary.converged && converged;
        p.w.assign(n + 1, 1.0);
        for (int j = 0; j <= n; ++j) p.w[j] = (j % 2 ? -1.0 : 1.0) * (j == 0 || j == n ? 0.5 : 1);
        panels.push_back(std::move(p));
        return;
      }
      if (last) {
        --splits_left_;
        const double mid = 0.5 * (lo + hi);
        build(lo, mid);
        build(mid, hi);
        return;
      }
    }
  }

  std::vector<Panel> panels;
  ChebyshevSummary summary;

 private:
  const VectorisedSampler& sampler_;
  const ChebyshevOptions& options_;
  const std::string& field_;
  double scale_ = 0;
  int splits_left_ = options_.max_panels - 1;
};

// The derivative of a panel's interpolant, as values at the same nodes: the
// differentiation matrix D_ij = (w_j / w_i) / (x_i - x_j), D_ii = -sum_{j != i} D_ij.
// The derivative has degree n - 1, so the barycentric formula on the nodes is exact.
Panel derivative(const Panel& p) {
  Panel d = p;
  const std::size_t n = p.x.size();
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0, diagonal = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dij = p.w[j] / p.w[i] / (p.x[i] - p.x[j]);
      sum += dij * p.f[j];
      diagonal -= dij;
    }
    d.f[i] = sum + diagonal * p.f[i];
  }
  return d;
}

AgeFunction from_panels(std::vector<Panel> built, double lo, double hi,
                        const std::string& description) {
  auto panels = std::make_shared<const std::vector<Panel>>(std::move(built));
  std::vector<double> breaks;
  for (std::size_t i = 1; i < panels->size(); ++i) breaks.push_back((*panels)[i].lo);
  auto evaluate = [panels, lo, hi](double t) {
    t = std::clamp(t, lo, hi);
    auto it = std::upper_bound(panels->begin(), panels->end(), t,
                               [](double v, const Panel& p) { return v < p.hi; });
    return (it == panels->end() ? panels->back() : *it)(t);
  };
  return AgeFunction::callable(evaluate, description, breaks);
}

std::vector<Panel> panels_of(const VectorisedSampler& sampler, double lo, double hi,
                             const std::string& field, const ChebyshevOptions& options,
                             ChebyshevSummary* summary) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw InputError(field, "[" + format_number(lo) + ", " + format_number(hi) + "]",
                     "the interval must be finite with lo < hi");
  }
  Builder builder(sampler, options, field);
  builder.build(lo, hi);
  builder.summary.panels = static_cast<int>(builder.panels.size());
  if (summary) *summary = builder.summary;
  return std::move(builder.panels);
}

}  // namespace

AgeFunction chebyshev_function(const VectorisedSampler& sampler, double lo, double hi,
                               const std::string& description, const std::string& field,
                               const ChebyshevOptions& options, ChebyshevSummary* summary) {
  return from_panels(panels_of(sampler, lo, hi, field, options, summary), lo, hi, description);
}

ChebyshevPair chebyshev_function_and_derivative(const VectorisedSampler& sampler, double lo,
                                                double hi, const std::string& description,
                                                const std::string& field,
                                                const ChebyshevOptions& options,
                                                ChebyshevSummary* summary) {
  std::vector<Panel> panels = panels_of(sampler, lo, hi, field, options, summary);
  std::vector<Panel> derivatives;
  for (const Panel& p : panels) derivatives.push_back(derivative(p));
  return {from_panels(std::move(panels), lo, hi, description),
          from_panels(std::move(derivatives), lo, hi, "d/dt " + description)};
}

}  // namespace yieldtrack
