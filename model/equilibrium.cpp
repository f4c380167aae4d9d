// D* (LotkaSharpe) and the equilibrium objects x*, g, k~, pi, Pi on one
// composite Gauss-Legendre rule whose panels are split at table nodes.
// Running integrals at the nodes use the panel interpolant (spectral for
// smooth data); values at an arbitrary age integrate mu afresh from the
// cached value at the panel's left edge.
#include <algorithm>
#include <cmath>

#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

namespace {

// The model's functions at the nodes of the rule.
struct NodeData {
  QuadratureRule rule;
  Eigen::VectorXd mortality, kernel, weight, cumulative;  // mu, k, p, int_0^a mu
};

Eigen::VectorXd sample(const AgeFunction& f, const Eigen::VectorXd& nodes,
                       const std::string& field) {
  Eigen::VectorXd values(nodes.size());
  f.evaluate(std::span(nodes.data(), nodes.size()), std::span(values.data(), values.size()));
  for (Eigen::Index i = 0; i < nodes.size(); ++i) {
    if (!std::isfinite(values[i]))
      throw InputError(field, f.description(),
                       "must be finite on [0, A]; at a = " + format_number(nodes[i]) + " it is " +
                           format_number(values[i]));
  }
  return values;
}

// Rounds of halving and the most panels they may reach.
constexpr int kRefinements = 10;
constexpr std::size_t kMostRefinedPanels = 4096;

// Halves in `edges` the panels where mu, k exp(-int mu) or p exp(-int mu) is
// not resolved (unresolved_panels, 1e-13 of its largest value): the panels
// follow the functions' own scales. False when none is (or the budget is spent).
bool refine(const NodeData& data, std::vector<double>& edges) {
  const Eigen::ArrayXd survival = (-data.cumulative.array()).exp();
  const Eigen::VectorXd kernel = (data.kernel.array() * survival).matrix();
  const Eigen::VectorXd weight = (data.weight.array() * survival).matrix();
  std::vector<int> panels;
  // The survival falls by at most e^{-20} across a panel where it is not
  // yet below 1e-300, so that the survival ratios S(s)/S(a) inside pi are
  // resolved too.
  const int n = data.rule.points;
  for (int j = 0; j < data.rule.panel_count(); ++j)
    if (data.cumulative[j * n] < 690.0 &&
        data.mortality.segment(j * n, n).maxCoeff() * (edges[j + 1] - edges[j]) > 20.0)
      panels.push_back(j);
  for (const Eigen::VectorXd* f : {&data.mortality, &kernel, &weight}) {
    const std::vector<int> own = unresolved_panels(data.rule, *f, f->cwiseAbs().maxCoeff(), 1e-13);
    panels.insert(panels.end(), own.begin(), own.end());
  }
  if (panels.empty() || edges.size() + panels.size() > kMostRefinedPanels + 1) return false;
  std::sort(panels.begin(), panels.end());
  panels.erase(std::unique(panels.begin(), panels.end()), panels.end());
  for (int j : panels) edges.push_back(0.5 * (edges[j] + edges[j + 1]));
  std::sort(edges.begin(), edges.end());
  return true;
}

NodeData node_data(const AgeModel& model, const EquilibriumOptions& options) {
  if (!(model.age_max > 0) || !std::isfinite(model.age_max))
    throw InputError("age_max", format_number(model.age_max), "must be a finite number > 0");
  NodeData data;
  std::vector<double> edges =
      gauss_legendre_rule(0.0, model.age_max, options.panels, options.points, breakpoints(model))
          .edges;
  for (int round = 0;; ++round) {
    data.rule = gauss_legendre_rule_on(edges, options.points);
    data.mortality = sample(model.mortality, data.rule.nodes, "mortality");
    data.kernel = sample(model.birth_kernel, data.rule.nodes, "birth_kernel");
    data.weight = sample(model.output_weight, data.rule.nodes, "output_weight");
    data.cumulative = data.rule.cumulative(data.mortality);
    if (round == kRefinements || !refine(data, edges)) break;
  }
  if (!(data.kernel.cwiseAbs().maxCoeff() > 0))
    if (const auto a = unresolved_positive_age(model.birth_kernel, model.age_max))
      throw InputError("age_max", format_number(model.age_max),
                       "the birth kernel is 0 at every quadrature node (" +
                           std::to_string(options.panels) + " panels of width " +
                           format_number(model.age_max / options.panels) + ") but k(" +
                           format_number(*a) + ") = " + format_number(model.birth_kernel(*a)) +
                           " > 0: the age axis is far longer than the ages where births happen; "
                           "set age_max to the oldest age that matters");
  return data;
}

// c_i = w_i k_i exp(-M_i), so that L(D) = sum c_i exp(-D a_i).
Eigen::ArrayXd lotka_weights(const NodeData& data) {
  return data.rule.weights.array() * data.kernel.array() * (-data.cumulative.array()).exp();
}

double solve_dilution(const NodeData& data, double age_max, double tolerance) {
  const Eigen::ArrayXd c = lotka_weights(data);
  const Eigen::ArrayXd a = data.rule.nodes.array();
  auto integral = [&](double d) { return (c * (-d * a).exp()).sum(); };
  auto slope = [&](double d) { return -(c * a * (-d * a).exp()).sum(); };
  const double cap = 700.0 / age_max;  // exp(D A) stays representable
  double l0 = integral(0.0);
  if (!std::isfinite(l0)) throw NumericalError("Lotka-Sharpe integral is not finite at D = 0");
  double lo, hi;
  if (l0 > 1.0) {
    lo = 0.0, hi = 1.0;
    while (integral(hi) > 1.0) {
      lo = hi, hi *= 2.0;
      if (hi > cap)
        throw InputError("birth_kernel", "int k exp(-int mu) = " + format_number(l0),
                         "no D* <= " + format_number(cap) +
                             " solves the Lotka-Sharpe condition 1 = int k exp(-D a - int mu)");
    }
  } else {
    if (!(l0 > 0.0))
      throw InputError("birth_kernel", "int k exp(-int mu) = " + format_number(l0),
                       "A1: the birth kernel must have a positive integral for D* to exist");
    hi = 0.0, lo = -1.0;
    while (integral(lo) < 1.0) {
      hi = lo, lo *= 2.0;
      if (lo < -cap)
        throw InputError("birth_kernel", "int k exp(-int mu) = " + format_number(l0),
                         "no D* >= " + format_number(-cap) +
                             " solves the Lotka-Sharpe condition 1 = int k exp(-D a - int mu)");
    }
  }
  // Safeguarded Newton on ln L(D) = 0 inside the bracket [lo, hi].
  double d = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double l = integral(d);
    if (l > 1.0)
      lo = d;
    else
      hi = d;
    const double step = -std::log(l) * l / slope(d);
    double next = d + step;
    if (!std::isfinite(next) || next <= lo || next >= hi) next = 0.5 * (lo + hi);
    const double change = std::abs(next - d);
    d = next;
    if (change <= tolerance * std::max(1.0, std::abs(d)) ||
        hi - lo <= tolerance * std::max(1.0, std::abs(d)))
      return d;
  }
  throw NumericalError("D*: safeguarded Newton did not converge in 200 iterations (bracket [" +
                       format_number(lo) + ", " + format_number(hi) + "])");
}

}  // namespace

double lotka_sharpe_integral(const AgeModel& model, double dilution,
                             const EquilibriumOptions& options) {
  const NodeData data = node_data(model, options);
  return (lotka_weights(data) * (-dilution * data.rule.nodes.array()).exp()).sum();
}

double equilibrium_dilution(const AgeModel& model, const EquilibriumOptions& options) {
  return solve_dilution(node_data(model, options), model.age_max, options.tolerance);
}

namespace {

// pi = int_a^A k~ / S(a) at the nodes. Where S is below 1e-3 (old ages, both
// numbers small: the quotient would lose digits, or be 0/0) the panels from
// the right end are done without it, each panel [., e] by
//   pi(a) = int_a^e k(s) exp(-D*(s-a) - int_a^s mu) ds + exp(-D*(e-a) - int_a^e mu) pi(e),
// int_a^s mu from the Legendre interpolant of mu, the first integral by the
// rule's points on [a, e].
Eigen::VectorXd adjoint_values(const AgeModel& model, const NodeData& data, double dilution,
                               const Eigen::VectorXd& tail, const Eigen::VectorXd& survival) {
  const QuadratureRule& rule = data.rule;
  const int n = rule.points;
  Eigen::VectorXd pi = (tail.array() / survival.array()).matrix();
  if (!(survival[survival.size() - 1] < 1e-3)) return pi;
  const PanelInterpolant mortality(rule, data.mortality);
  const GaussLegendreUnit unit = gauss_legendre_unit(rule.points);
  std::vector<double> ages(n), kernel(n);
  double after = 0.0;  // pi at the panel's right edge
  for (int j = rule.panel_count() - 1; j >= 0 && survival[j * n] < 1e-3; --j) {
    const double e = rule.edges[j + 1], m_e = mortality.panel_integral(j, e);
    auto at = [&](double a) {
      const double m_a = mortality.panel_integral(j, a), half = 0.5 * (e - a), mid = 0.5 * (e + a);
      for (int i = 0; i < n; ++i) ages[i] = mid + half * unit.nodes[i];
      model.birth_kernel.evaluate(ages, kernel);
      double sum = 0.0;
      for (int i = 0; i < n; ++i)
        sum += half * unit.weights[i] * kernel[i] *
               std::exp(-dilution * (ages[i] - a) - (mortality.panel_integral(j, ages[i]) - m_a));
      return sum + std::exp(-dilution * (e - a) - (m_e - m_a)) * after;
    };
    for (int i = 0; i < n; ++i) pi[j * n + i] = at(rule.nodes[j * n + i]);
    after = at(rule.edges[j]);
  }
  return pi;
}

}  // namespace

Equilibrium Equilibrium::compute(const AgeModel& model, const EquilibriumOptions& options) {
  const NodeData data = node_data(model, options);
  Equilibrium e;
  e.model_ = model;
  e.rule_ = data.rule;
  e.dilution_ = solve_dilution(data, model.age_max, options.tolerance);
  const QuadratureRule& rule = e.rule_;
  const Eigen::ArrayXd a = rule.nodes.array();
  e.mortality_cumulative_nodes_ = data.cumulative;
  e.survival_nodes_ = (-e.dilution_ * a - data.cumulative.array()).exp().matrix();
  e.kernel_nodes_ = (data.kernel.array() * e.survival_nodes_.array()).matrix();
  e.tail_nodes_ = rule.tail(e.kernel_nodes_);
  e.output_normaliser_ = rule.integrate((data.weight.array() * e.survival_nodes_.array()).matrix());
  if (!(e.output_normaliser_ > 0))
    throw InputError("output_weight", model.output_weight.description(),
                     "A1: <p, x*> must be positive (p >= 0 with positive integral); found " +
                         format_number(e.output_normaliser_));
  e.profile_nodes_ = e.survival_nodes_ / e.output_normaliser_;
  e.g_nodes_ = (e.profile_nodes_.array() * data.weight.array()).matrix();
  e.adjoint_nodes_ = adjoint_values(model, data, e.dilution_, e.tail_nodes_, e.survival_nodes_);
  e.mean_age_ = rule.integrate((a * e.kernel_nodes_.array()).matrix());
  e.pi_xstar_ = rule.integrate((e.adjoint_nodes_.array() * e.profile_nodes_.array()).matrix());
  const int panels = rule.panel_count(), n = rule.points;
  e.mortality_before_edge_.assign(panels, 0.0);
  e.tail_after_edge_.assign(panels, 0.0);
  for (int j = 1; j < panels; ++j)
    e.mortality_before_edge_[j] =
        e.mortality_before_edge_[j - 1] +
        rule.weights.segment((j - 1) * n, n).dot(data.mortality.segment((j - 1) * n, n));
  for (int j = panels - 2; j >= 0; --j)
    e.tail_after_edge_[j] =
        e.tail_after_edge_[j + 1] +
        rule.weights.segment((j + 1) * n, n).dot(e.kernel_nodes_.segment((j + 1) * n, n));
  return e;
}

double Equilibrium::cumulative_mortality(double a) const {
  a = std::clamp(a, 0.0, model_.age_max);
  const int j = rule_.panel_of(a);
  const double lo = rule_.edges[j];
  if (a <= lo) return mortality_before_edge_[j];
  // The rule on [lo, a] (gauss_legendre_rule(lo, a, 1, points)) without building it.
  const GaussLegendreUnit unit = gauss_legendre_unit(rule_.points);
  const double half = 0.5 * (a - lo), mid = 0.5 * (a + lo);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < unit.nodes.size(); ++i)
    sum += half * unit.weights[i] * model_.mortality(mid + half * unit.nodes[i]);
  return mortality_before_edge_[j] + sum;
}

double Equilibrium::survival(double a) const {
  return std::exp(-dilution_ * a - cumulative_mortality(a));
}

double Equilibrium::normalised_kernel(double a) const {
  return model_.birth_kernel(a) * survival(a);
}

double Equilibrium::kernel_tail(double a) const {
  a = std::clamp(a, 0.0, model_.age_max);
  const int j = rule_.panel_of(a);
  const double hi = rule_.edges[j + 1];
  if (a >= hi) return tail_after_edge_[j];
  // On [a, hi]: int_0^x mu = M(a) + int_a^x mu through the sub-rule's interpolant.
  const QuadratureRule sub = gauss_legendre_rule(a, hi, 1, rule_.points);
  Eigen::VectorXd mu(sub.nodes.size()), k(sub.nodes.size());
  for (Eigen::Index i = 0; i < sub.nodes.size(); ++i) {
    mu[i] = model_.mortality(sub.nodes[i]);
    k[i] = model_.birth_kernel(sub.nodes[i]);
  }
  const Eigen::ArrayXd m = cumulative_mortality(a) + sub.cumulative(mu).array();
  const Eigen::ArrayXd kt = k.array() * (-dilution_ * sub.nodes.array() - m).exp();
  return tail_after_edge_[j] + sub.integrate(kt.matrix());
}

double Equilibrium::mean_age() const { return mean_age_; }

double Equilibrium::profile(double a) const { return survival(a) / output_normaliser_; }

std::optional<Interval> Equilibrium::profile_enclosure(double from, double to) const {
  const std::optional<Interval> mu = model_.mortality.enclose(0.0, to);
  if (!mu) return std::nullopt;
  const Interval rate = Interval::point(dilution_) + *mu;
  return exp(-(rate * Interval{from, to, true})) / Interval::point(output_normaliser_);
}

double Equilibrium::output_kernel(double a) const { return profile(a) * model_.output_weight(a); }

double Equilibrium::adjoint(double a) const { return kernel_tail(a) / survival(a); }

double Equilibrium::projection(const std::function<double(double)>& f) const {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < rule_.nodes.size(); ++i)
    sum += rule_.weights[i] * adjoint_nodes_[i] * f(rule_.nodes[i]);
  return sum / pi_xstar_;
}

}  // namespace yieldtrack
