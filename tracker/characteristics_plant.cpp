#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/tracker/characteristics_plant.h>

namespace yieldtrack {
namespace {

// 1 / prod_{s != r} (r - s) for the nodes 0..p.
std::vector<double> lagrange_scales(int p) {
  std::vector<double> scale(p + 1);
  for (int r = 0; r <= p; ++r) {
    double denominator = 1.0;
    for (int s = 0; s <= p; ++s) {
      if (s != r) denominator *= r - s;
    }
    scale[r] = 1.0 / denominator;
  }
  return scale;
}

// Lagrange basis weights on nodes 0..p at local abscissa x, in O(p) without
// divisions: w_r = scale_r prod_{s < r} (x - s) prod_{s > r} (x - s).
void lagrange_weights(int p, const double* scale, double x, double* w) {
  double left = 1.0;
  for (int r = 0; r <= p; ++r) {
    w[r] = scale[r] * left;
    left *= x - r;
  }
  double right = 1.0;
  for (int r = p; r >= 0; --r) {
    w[r] *= right;
    right *= x - r;
  }
}

// Coefficients B[d][r][k] of u^k in the Lagrange basis polynomial L_r of
// nodes 0..p, as a polynomial in u = x - d - 1/2 (the centre of the grid
// interval at offset d from the stencil start): L_r = scale_r prod_{s != r} (u - (s - d - 1/2)).
std::vector<double> centred_basis(int p, const std::vector<double>& scale) {
  std::vector<double> basis(static_cast<std::size_t>(p) * (p + 1) * (p + 1), 0.0);
  std::vector<double> poly(p + 1);
  for (int d = 0; d < p; ++d) {
    for (int r = 0; r <= p; ++r) {
      std::fill(poly.begin(), poly.end(), 0.0);
      poly[0] = scale[r];
      int degree = 0;
      for (int s = 0; s <= p; ++s) {
        if (s == r) continue;
        double root = s - d - 0.5;
        for (int k = ++degree; k >= 0; --k) {
          poly[k] = (k > 0 ? poly[k - 1] : 0.0) - root * poly[k];
        }
      }
      std::copy(poly.begin(), poly.end(), &basis[(d * (p + 1) + r) * (p + 1)]);
    }
  }
  return basis;
}

// sum_k c_k u^k, k = 0..p, by Horner.
inline double horner(const double* c, int p, double u) {
  double sum = c[p];
  for (int k = p - 1; k >= 0; --k) sum = sum * u + c[k];
  return sum;
}
// The same with the degree fixed at compile time (unrolled).
template <int P>
double horner(const double* c, double u) {
  return horner(c, P, u);
}

// y_r += alpha x_r, r = 0..p (x and y do not overlap).
inline void axpy(int p, double alpha, const double* __restrict x, double* __restrict y) {
  for (int r = 0; r <= p; ++r) y[r] += alpha * x[r];
}
// The same at the default degree, unrolled and vectorised (the same numbers).
inline void stencil_axpy(int p, double alpha, const double* __restrict x, double* __restrict y) {
  constexpr int kDefault = CharacteristicsOptions{}.degree;
  if (p == kDefault) {
    axpy(kDefault, alpha, x, y);
  } else {
    axpy(p, alpha, x, y);
  }
}

void validate(const CharacteristicsOptions& o) {
  if (o.steps_per_unit_age &&
      (!(*o.steps_per_unit_age > 0) || !std::isfinite(*o.steps_per_unit_age))) {
    throw InputError("simulation.steps_per_age", format_number(*o.steps_per_unit_age),
                     "must be a positive number");
  }
  if (o.degree < 1 || o.degree > 12) {
    throw InputError("simulation.degree", std::to_string(o.degree), "must be in [1, 12]");
  }
  if (o.gauss_points < 2 || o.gauss_points > 20) {
    throw InputError("simulation.gauss_points", std::to_string(o.gauss_points),
                     "must be in [2, 20]");
  }
}

// The grid intervals holding a breakpoint of mu, k or p (not at a grid
// point), each with the breakpoints inside it.
std::map<int, std::vector<double>> kinked_panels(const AgeModel& model, double dt, int panels) {
  std::map<int, std::vector<double>> kinked;
  for (double e : breakpoints(model)) {
    const double r = e / dt;
    const int j = static_cast<int>(std::floor(r));
    if (std::abs(r - std::round(r)) <= 1e-9 || j < 0 || j >= panels) continue;
    kinked[j].push_back(e);
  }
  return kinked;
}

// On the grid interval [lo, lo + dt]: the values at the q Gauss nodes (unit
// abscissae x on [0, 1]) of the Legendre projection of degree q - 1 of f, its
// coefficients integrated by 20-point rules split at `cuts`. The interval's
// q-point rule then integrates f times any polynomial of degree < q (the
// interpolated psi has degree p < q) as those split rules do, kink included.
void project_kinked_panel(const std::function<double(double)>& f, double lo, double dt,
                          const std::vector<double>& cuts, const std::vector<double>& x,
                          double* values) {
  const int q = static_cast<int>(x.size());
  const QuadratureRule split = gauss_legendre_rule(lo, lo + dt, 1, 20, cuts);
  auto legendre = [q](double t, std::vector<double>& p) {  // P_0..P_{q-1} at t in [-1, 1]
    p.assign(q, 1.0);
    if (q > 1) p[1] = t;
    for (int n = 1; n + 1 < q; ++n) p[n + 1] = ((2 * n + 1) * t * p[n] - n * p[n - 1]) / (n + 1);
  };
  std::vector<double> coefficients(q, 0.0), p;
  for (Eigen::Index i = 0; i < split.nodes.size(); ++i) {
    const double a = split.nodes[i], value = f(a) * split.weights[i];
    legendre(2 * (a - lo) / dt - 1, p);
    for (int n = 0; n < q; ++n) coefficients[n] += (2 * n + 1) / dt * value * p[n];
  }
  for (int k = 0; k < q; ++k) {
    legendre(2 * x[k] - 1, p);
    values[k] = 0.0;
    for (int n = 0; n < q; ++n) values[k] += coefficients[n] * p[n];
  }
}

}  // namespace

double resolved_steps_per_unit_age(const CharacteristicsOptions& options, double age_max) {
  return options.steps_per_unit_age.value_or(64.0 / age_max);
}

CharacteristicsPlant::CharacteristicsPlant(const Equilibrium& equilibrium, const AgeFunction& x0,
                                           double horizon, const CharacteristicsOptions& options)
    : x0_(x0), equilibrium_(std::make_shared<Equilibrium>(equilibrium)) {
  validate(options);
  if (!(horizon > 0) || !std::isfinite(horizon)) {
    throw InputError("simulation.horizon", format_number(horizon), "must be positive");
  }
  age_max_ = equilibrium.model().age_max;
  dilution_ = equilibrium.dilution();
  horizon_ = horizon;
  p_ = options.degree;
  q_ = options.gauss_points;
  m_ = std::max(p_ + 1, static_cast<int>(
                            std::ceil(age_max_ * resolved_steps_per_unit_age(options, age_max_))));
  dt_ = age_max_ / m_;
  inverse_dt_ = 1.0 / dt_;
  // Whole segments [j A, (j + 1) A], the last one ending beyond the horizon.
  int segments = static_cast<int>(std::ceil((horizon + dt_) / age_max_));
  nodes_ = std::max(segments, 2) * m_;
  projection_ = equilibrium.projection([&](double a) { return x0(a); });
  if (!(projection_ > 0) || !std::isfinite(projection_)) {
    throw InputError("initial_profile", format_number(projection_),
                     "Pi(x0) must be positive (the profile carries no reproducing mass)");
  }
  find_segments(x0);
  precompute_panels(equilibrium, x0);
  precompute_stencils();
  solve();
}

void CharacteristicsPlant::find_segments(const AgeFunction& x0) {
  // psi and h lose smoothness at t = j A and, for a kink of x0 at age e, at
  // t = j A - e. Such times on the grid end a segment (stencils stay inside).
  std::vector<int> candidates;
  for (int j = 0; j * m_ <= nodes_; ++j) candidates.push_back(j * m_);
  for (double e : x0.breakpoints(0.0, age_max_)) {
    double r = (age_max_ - e) / dt_;
    int k = static_cast<int>(std::lround(r));
    if (e <= 0 || e >= age_max_ || std::abs(r - k) > 1e-9) continue;
    for (int node = k; node < nodes_; node += m_) candidates.push_back(node);
  }
  std::sort(candidates.begin(), candidates.end());
  boundaries_ = {0};
  for (int c : candidates) {
    if (c - boundaries_.back() >= p_) {
      boundaries_.push_back(c);
    } else if (c % m_ == 0 && boundaries_.size() > 1) {
      boundaries_.back() = c;  // a multiple of A wins over a nearby kink
    }
  }
  if (boundaries_.back() != nodes_) boundaries_.back() = nodes_;
}

void CharacteristicsPlant::precompute_panels(const Equilibrium& equilibrium,
                                             const AgeFunction& x0) {
  QuadratureRule unit = gauss_legendre_rule(0.0, 1.0, 1, q_);
  gauss_x_.assign(unit.nodes.data(), unit.nodes.data() + q_);
  gauss_w_.assign(unit.weights.data(), unit.weights.data() + q_);
  kernel_.resize(m_ * q_);
  output_kernel_.resize(m_ * q_);
  psi0_.resize(m_ * q_);
  // One survival S(a) per node: k~ = k S, x* = S / <p, S>, g = x* p.
  const AgeModel& model = equilibrium.model();
  const double normalise = equilibrium.profile(0.0) / equilibrium.survival(0.0);
  std::vector<double> ages(m_ * q_);
  for (int j = 0; j < m_; ++j)
    for (int k = 0; k < q_; ++k) ages[j * q_ + k] = (j + gauss_x_[k]) * dt_;
  model.birth_kernel.evaluate(ages, kernel_);
  model.output_weight.evaluate(ages, output_kernel_);
  x0.evaluate(ages, psi0_);
  for (std::size_t idx = 0; idx < ages.size(); ++idx) {
    double survival = equilibrium.survival(ages[idx]), profile = survival * normalise;
    kernel_[idx] *= survival;
    output_kernel_[idx] *= profile;
    psi0_[idx] = psi0_[idx] / (profile * projection_) - 1.0;
  }
  // A kink of mu, k or p inside a grid interval: that panel's k~ and g are
  // replaced by their projections integrated on both sides of the kink.
  for (const auto& [j, cuts] : kinked_panels(model, dt_, m_)) {
    const double lo = j * dt_;
    project_kinked_panel([&](double a) { return model.birth_kernel(a) * equilibrium.survival(a); },
                         lo, dt_, cuts, gauss_x_, &kernel_[j * q_]);
    project_kinked_panel(
        [&](double a) { return model.output_weight(a) * equilibrium.survival(a) * normalise; }, lo,
        dt_, cuts, gauss_x_, &output_kernel_[j * q_]);
  }
}

void CharacteristicsPlant::precompute_stencils() {
  // Panel j at Gauss node k evaluates psi at (i + 1 - xi_k) dt, i = n - j - 1.
  lagrange_scale_ = lagrange_scales(p_);
  lagrange_.resize(p_ * q_ * (p_ + 1));
  for (int offset = 0; offset < p_; ++offset) {
    for (int k = 0; k < q_; ++k) {
      lagrange_weights(p_, lagrange_scale_.data(), offset + 1.0 - gauss_x_[k],
                       &lagrange_[(offset * q_ + k) * (p_ + 1)]);
    }
  }
  // Interpolation stencil of each grid interval, inside its segment.
  start_.resize(nodes_);
  for (std::size_t s = 0; s + 1 < boundaries_.size(); ++s) {
    for (int i = boundaries_[s]; i < boundaries_[s + 1]; ++i) {
      start_[i] = std::clamp(i - (p_ - 1) / 2, boundaries_[s], boundaries_[s + 1] - p_);
    }
  }
}

// The rows of int_0^A kernel(a) psi(t_n - a) da over computed psi. Panel j of
// row n covers the grid interval i = n - j - 1; its stencil starts at
// clamp(i - (p-1)/2, lo, min(end, hi) - p) for i's segment [lo, end) and the
// last usable node hi, i.e. at offset o = i - start in [0, p). The Gauss points
// of panel j collapse into W[j][o][r] = dt sum_k w_k kernel_jk L_{o,k,r}, and a
// row is fixed by its panels' offsets, which depend on n only through the
// nearby segment boundaries: rows are assembled once per distinct signature.
class CharacteristicsPlant::RowCache {
 public:
  RowCache(const CharacteristicsPlant& plant, const std::vector<double>& kernel)
      : plant_(plant), width_(plant.m_ + 2 * plant.p_ - 1), shift_(plant.m_ + plant.p_ - 1) {
    const int m = plant.m_, p = plant.p_, q = plant.q_;
    collapsed_.assign(static_cast<std::size_t>(m) * p * (p + 1), 0.0);
    for (int j = 0; j < m; ++j) {
      for (int o = 0; o < p; ++o) {
        double* w = &collapsed_[(j * p + o) * (p + 1)];
        for (int k = 0; k < q; ++k) {
          double c = plant.dt_ * plant.gauss_w_[k] * kernel[j * q + k];
          stencil_axpy(p, c, &plant.lagrange_[(o * q + k) * (p + 1)], w);
        }
      }
    }
  }

  int shift() const { return shift_; }

  // Coefficients of psi_{n+e} at index e + shift(); stencils end at node hi.
  const double* row(int n, int hi) {
    signature(n, hi);
    auto [it, inserted] = rows_.try_emplace(key_);
    if (inserted) assemble(n, hi, it->second);
    return it->second.data();
  }

 private:
  // What row n depends on, relative to n: its number of panels min(n, m), the
  // segment boundaries within [n - m - p, n + p] and hi - n (up to p + 1). A
  // boundary farther away never binds a clamp of an interval in [n - m, n - 1].
  void signature(int n, int hi) {
    const std::vector<int>& b = plant_.boundaries_;
    const int m = plant_.m_, p = plant_.p_;
    key_.assign({std::min(n, m), std::min(hi - n, p + 1)});
    auto it = std::lower_bound(b.begin(), b.end(), n - m - p);
    for (; it != b.end() && *it <= n + p; ++it) key_.push_back(*it - n);
  }
  // Panel j covers interval n - j - 1; its stencil offset o, then W[j][o] in place.
  void assemble(int n, int hi, std::vector<double>& row) const {
    const std::vector<int>& b = plant_.boundaries_;
    const int p = plant_.p_, panels = std::min(n, plant_.m_);
    row.assign(width_, 0.0);
    if (panels == 0) return;
    std::size_t s = std::upper_bound(b.begin(), b.end(), n - 1) - b.begin() - 1;
    for (int j = 0; j < panels; ++j) {
      int interval = n - j - 1;
      while (interval < b[s]) --s;
      int top = std::min(b[s + 1], hi);
      int o = interval - std::clamp(interval - (p - 1) / 2, b[s], top - p);
      stencil_axpy(p, 1.0, &collapsed_[(j * p + o) * (p + 1)], &row[shift_ - j - 1 - o]);
    }
  }

  const CharacteristicsPlant& plant_;
  int width_, shift_;
  std::vector<double> collapsed_;  // W[j][o][r]
  std::vector<int> key_;           // signature of the current row
  struct Hash {
    std::size_t operator()(const std::vector<int>& key) const {
      std::size_t h = key.size();
      for (int v : key) h = h * 1000003u ^ static_cast<std::size_t>(v + 0x9e3779b9);
      return h;
    }
  };
  std::unordered_map<std::vector<int>, std::vector<double>, Hash> rows_;
};

double CharacteristicsPlant::history_integral(const std::vector<double>& kernel, int n) const {
  double sum = 0.0;
  for (int i = 0; i + n < m_; ++i) {
    for (int k = 0; k < q_; ++k) {
      sum += gauss_w_[k] * kernel[(i + n) * q_ + k] * psi0_[i * q_ + k];
    }
  }
  return sum * dt_;
}

void CharacteristicsPlant::solve_renewal(RowCache& rows) {
  psi_.assign(nodes_ + 1, 0.0);
  psi_[0] = history_integral(kernel_, 0);  // psi(0+) = int k~ psi0 (= psi0(0) under A3)
  const int shift = rows.shift();
  // sum of row[idx] psi[idx] over first <= idx <= last (idx = node + e).
  auto known = [&](const double* row, int node, int last) {
    double sum = 0.0;
    for (int idx = std::max(0, node - shift); idx <= last; ++idx) {
      sum += row[idx - node + shift] * psi_[idx];
    }
    return sum;
  };
  std::size_t next_block = 0;  // boundaries_[next_block]: start of the next block
  int n = 1;
  while (n <= nodes_) {
    while (next_block + 1 < boundaries_.size() && boundaries_[next_block] < n - 1) ++next_block;
    if (next_block + 1 < boundaries_.size() && boundaries_[next_block] == n - 1) {
      ++next_block;
      // Unknowns psi_n .. psi_{n+p-1}, stencils closed at hi = n - 1 + p.
      int s = n - 1, hi = s + p_;
      Eigen::MatrixXd matrix = Eigen::MatrixXd::Identity(p_, p_);
      Eigen::VectorXd rhs(p_);
      for (int r = 0; r < p_; ++r) {
        int node = n + r;
        const double* row = rows.row(node, hi);
        rhs(r) = history_integral(kernel_, node) + known(row, node, s);
        for (int c = 0; c < p_; ++c) matrix(r, c) -= row[s + 1 + c - node + shift];
      }
      Eigen::VectorXd solution = matrix.partialPivLu().solve(rhs);
      for (int r = 0; r < p_; ++r) psi_[n + r] = solution(r);
      n += p_;
      continue;
    }
    const double* row = rows.row(n, n);
    double value = history_integral(kernel_, n) + known(row, n, n - 1);
    psi_[n] = value / (1.0 - row[shift]);
    ++n;
  }
  for (double v : psi_) {
    if (!std::isfinite(v)) throw NumericalError("characteristics plant: non-finite psi");
  }
}

void CharacteristicsPlant::solve() {
  RowCache renewal_rows(*this, kernel_);
  solve_renewal(renewal_rows);
  RowCache output_rows(*this, output_kernel_);
  compute_output(output_rows);
  precompute_output_polynomials();
}

void CharacteristicsPlant::precompute_output_polynomials() {
  const int p = p_;
  const std::vector<double> basis = centred_basis(p, lagrange_scale_);
  h_coefficients_.assign(static_cast<std::size_t>(nodes_) * (p + 1), 0.0);
  for (int i = 0; i < nodes_; ++i) {
    const int start = start_[i];
    const double* b = &basis[(i - start) * (p + 1) * (p + 1)];
    double c[16] = {};
    for (int r = 0; r <= p; ++r) stencil_axpy(p, h_[start + r], &b[r * (p + 1)], c);
    std::copy(c, c + p + 1, &h_coefficients_[i * (p + 1)]);
  }
}

void CharacteristicsPlant::compute_output(RowCache& rows) {
  h_.assign(nodes_ + 1, 0.0);
  const int shift = rows.shift(), last = shift + p_ - 1;
  for (int n = 0; n <= nodes_; ++n) {
    const double* row = rows.row(n, nodes_);
    double integral = history_integral(output_kernel_, n);
    int from = std::max(0, n - shift), to = std::min(nodes_, n - shift + last);
    for (int idx = from; idx <= to; ++idx) integral += row[idx - n + shift] * psi_[idx];
    h_[n] = projection_ * (1.0 + integral);
  }
}

double CharacteristicsPlant::interpolate(const std::vector<double>& values, double t) const {
  double x = t / dt_;
  int interval = std::clamp(static_cast<int>(std::floor(x)), 0, nodes_ - 1);
  int start = start_[interval];
  double w[16];
  lagrange_weights(p_, lagrange_scale_.data(), x - start, w);
  double sum = 0.0;
  for (int r = 0; r <= p_; ++r) sum += w[r] * values[start + r];
  return sum;
}

double CharacteristicsPlant::free_output(double t) const {
  double x = t * inverse_dt_;
  // floor(x) clamped to the intervals (x >= 0 truncates to floor; x < 0 goes to interval 0).
  int interval = x > 0 ? std::min(static_cast<int>(x), nodes_ - 1) : 0;
  double u = x - interval - 0.5;
  const double* c = &h_coefficients_[interval * (p_ + 1)];
  return p_ == CharacteristicsOptions{}.degree ? horner<CharacteristicsOptions{}.degree>(c, u)
                                               : horner(c, p_, u);
}

double CharacteristicsPlant::psi(double tau) const {
  if (tau < 0) {
    double a = std::min(-tau, age_max_);
    return x0_(a) / (equilibrium_->profile(a) * projection_) - 1.0;
  }
  return interpolate(psi_, tau);
}

}  // namespace yieldtrack
