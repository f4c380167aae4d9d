// The Riemann enclosure of the weighted B3 integral (model/b3_enclosure.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <yieldtrack/model/b3_enclosure.h>

namespace yieldtrack {

namespace {

// The equilibrium's panel edges, each panel cut into `per_panel` equal cells.
std::vector<double> cell_edges(const QuadratureRule& rule, int per_panel) {
  std::vector<double> edges;
  for (int j = 0; j < rule.panel_count(); ++j)
    for (int i = 0; i < per_panel; ++i)
      edges.push_back(rule.edges[j] + (rule.edges[j + 1] - rule.edges[j]) * i / per_panel);
  edges.push_back(rule.edges.back());
  return edges;
}

// f on [a, b] for every value of the constants in `box` (a formula's tree
// with the box's intervals; otherwise f's own enclosure); nullopt when unbounded.
std::optional<Interval> enclose_on_box(const AgeFunction& f, double a, double b,
                                       const ConstantIntervals& box) {
  std::optional<Interval> e;
  if (box.empty() || !f.tree())
    e = f.enclose(a, b);
  else
    e = f.tree()->enclose(Interval{a, b, true}, box);
  if (!e || !e->bounded()) return std::nullopt;
  return e;
}

// K_i, the enclosures of k~ on the cells for every D* in `dilution` and
// every constant value in `box`; nullopt when k or mu has no bounded enclosure.
std::optional<std::vector<Interval>> kernel_cells(const AgeModel& model,
                                                  const ConstantIntervals& box,
                                                  const Interval& dilution,
                                                  const std::vector<double>& x) {
  std::vector<Interval> kernel;
  Interval cumulative = Interval::point(0.0);  // M_i
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const std::optional<Interval> mu = enclose_on_box(model.mortality, x[i], x[i + 1], box);
    const std::optional<Interval> k = enclose_on_box(model.birth_kernel, x[i], x[i + 1], box);
    if (!mu || !k) return std::nullopt;
    const Interval width = Interval::point(x[i + 1]) - Interval::point(x[i]);
    const Interval ages{x[i], x[i + 1], true};
    const Interval within = Interval{0.0, width.hi, true} * *mu;
    kernel.push_back(*k * exp(-(dilution * ages + cumulative + within)));
    cumulative = cumulative + width * *mu;
  }
  return kernel;
}

// The enclosure of I on the cells `x`; its `integral` is entire() when unproven.
B3Enclosure enclose_on(const AgeModel& model, const ConstantIntervals& box,
                       const Interval& dilution, const std::vector<double>& x, double sigma,
                       double lambda) {
  B3Enclosure result;
  result.cells = static_cast<int>(x.size()) - 1;
  const std::optional<std::vector<Interval>> kernel = kernel_cells(model, box, dilution, x);
  if (!kernel) return result;
  const std::size_t n = kernel->size();
  std::vector<Interval> width(n), after(n + 1, Interval::point(0.0));
  Interval mean = Interval::point(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    width[i] = Interval::point(x[i + 1]) - Interval::point(x[i]);
    mean = mean + width[i] * Interval{x[i], x[i + 1], true} * (*kernel)[i];
  }
  for (std::size_t i = n; i-- > 0;) after[i] = after[i + 1] + width[i] * (*kernel)[i];
  if (!(mean.lo > 0)) return result;
  const Interval weight_lambda = Interval::point(lambda) / mean;
  Interval integral = Interval::point(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Interval ages{x[i], x[i + 1], true};
    const Interval tail = after[i + 1] + Interval{0.0, width[i].hi, true} * (*kernel)[i];
    integral = integral + width[i] * exp(Interval::point(sigma) * ages) *
                              abs((*kernel)[i] - weight_lambda * tail);
  }
  result.proven = integral.bounded();
  result.integral = integral;
  return result;
}

}  // namespace

double B3Enclosure::error_bound(double value) const {
  if (!proven) return std::numeric_limits<double>::infinity();
  return std::max(integral.hi - value, value - integral.lo);
}

B3Enclosure enclose_b3_integral(const Equilibrium& equilibrium, const ConstantIntervals& box,
                                const Interval& dilution, double sigma, double lambda,
                                const B3EnclosureOptions& options) {
  const int panels = equilibrium.rule().panel_count();
  B3Enclosure best;
  double previous = std::numeric_limits<double>::infinity();
  for (int per_panel = std::max(1, 256 / panels);; per_panel *= 2) {
    best = enclose_on(equilibrium.model(), box, dilution, cell_edges(equilibrium.rule(), per_panel),
                      sigma, lambda);
    const double width = best.integral.hi - best.integral.lo;
    // The quadrature's width falls like 1/cells: stop when even max_cells
    // would not reach the target, or when doubling the cells no longer
    // narrows it much (over a box its width is the box's, not the cells').
    if (!best.proven || width <= options.width ||
        width / options.width * best.cells > 2.0 * options.max_cells ||
        2 * best.cells > options.max_cells || width > 0.75 * previous)
      return best;
    previous = width;
  }
}

B3Enclosure enclose_b3_integral(const Equilibrium& equilibrium, double sigma, double lambda,
                                const B3EnclosureOptions& options) {
  return enclose_b3_integral(equilibrium, {}, Interval::point(equilibrium.dilution()), sigma,
                             lambda, options);
}

}  // namespace yieldtrack
