// GalerkinPlant: the paper's section 6 (PDE_weak, lambda_dot) with closed-form
// propagation. All integrals use a PanelRule on [0, A] (Gauss-Legendre panels
// split at the breakpoints of mu, k, p and x0); x0' comes from the panel's
// spectral differentiation, x*' = -(D* + mu) x* and the pair derivatives are
// analytic:
//   C = cos(w a) e^{sig a} x*:  C' = (sig - D* - mu) C - w S
//   S = sin(w a) e^{sig a} x*:  S' = (sig - D* - mu) S + w C.
// K = M^{-1} N is diagonalised once, K = V diag(nu) V^{-1}, so that in the
// frame scaled by e^{-D* t}
//   lambda_s(t) = Re sum_i V_i (V^{-1} lambda0)_i e^{(nu_i - D*) t},
//   h(t) = p^T lambda_s(t),   r_free(t)^2 = lambda_s^T G lambda_s,
// with G the Gram matrix of the residual columns phi_j' + mu phi_j + (phi^T K)_j.
// An ill-conditioned V falls back to the matrix exponential. h(t) is then
// evaluated from a table of its Taylor coefficients at t_j = j step (tabulate()),
// with no complex exponential per call.
#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <unsupported/Eigen/MatrixFunctions>

#include "tracker/galerkin_panels.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack {

namespace {

using Complex = std::complex<double>;

// std::lround(x) (halves away from zero) without the library call for x >= 0,
// where x - trunc(x) is exact.
inline long nearest_node(double x) {
  if (!(x >= 0) || x > 1e15) return std::lround(x);
  long j = static_cast<long>(x);
  return x - static_cast<double>(j) >= 0.5 ? j + 1 : j;
}

constexpr double kSpanTolerance = 1e-8;        // x0 this close to the span: drop phi1
constexpr double kDependenceTolerance = 1e-5;  // closer than this (not in it): M ill-conditioned
constexpr double kMassConditionLimit = 1e12;   // trial functions numerically dependent
constexpr double kMatchTolerance = 1e-6;       // eigenvalue = D* + s, relative
constexpr double kEigenvectorConditionLimit = 1e8;
constexpr double kCompatibilityTolerance = 1e-6;

std::string describe(Complex z) {
  std::string text = format_number(z.real());
  if (z.imag() != 0.0)
    text += (z.imag() < 0 ? " - " : " + ") + format_number(std::abs(z.imag())) + "j";
  return text;
}

// The roots with Im s > 0, by decreasing real part.
std::vector<Complex> upper_roots(const Spectrum& spectrum) {
  std::vector<Complex> roots;
  for (Complex s : spectrum.roots)
    if (s.imag() > 1e-10 * std::max(1.0, std::abs(s))) roots.push_back(s);
  std::stable_sort(roots.begin(), roots.end(),
                   [](Complex a, Complex b) { return a.real() > b.real(); });
  return roots;
}

void validate(const GalerkinOptions& options, double horizon, std::size_t available) {
  if (options.basis != "paper" && options.basis != "modal")
    throw InputError("simulation.basis", "\"" + options.basis + "\"",
                     "must be \"paper\" (x0, x*, cos/sin pairs) or \"modal\" (x*, pairs)");
  if (options.pairs < 0)
    throw InputError("simulation.pairs", std::to_string(options.pairs), "must be >= 0");
  if (static_cast<std::size_t>(options.pairs) > available)
    throw InputError("simulation.pairs", std::to_string(options.pairs),
                     "needs that many complex characteristic roots with Im s > 0, but the "
                     "spectrum has only " +
                         std::to_string(available) + "; use at most " + std::to_string(available) +
                         " pairs or widen the spectrum search box");
  if (!(horizon > 0.0) || !std::isfinite(horizon))
    throw InputError("simulation.horizon", format_number(horizon), "must be positive and finite");
  if (options.quadrature_panels < 1 || options.quadrature_points < 2)
    throw InputError("simulation.quadrature",
                     std::to_string(options.quadrature_panels) + " x " +
                         std::to_string(options.quadrature_points),
                     "needs at least 1 panel and 2 points per panel");
}

Eigen::VectorXd sample(const AgeFunction& f, const Eigen::VectorXd& nodes) {
  return nodes.unaryExpr([&](double a) { return f(a); });
}

// Trial functions and their derivatives at the nodes, one column each.
struct TrialFunctions {
  Eigen::MatrixXd value, slope;
};

// The model's functions at the nodes: mu, p, k, S(a) = exp(-D* a - int mu), x* = S / <p, S>.
struct ModelNodes {
  Eigen::VectorXd mortality, weight, kernel, survival, xstar;
};

// int_0^a mu comes from the panels' own spectral integration of the sampled mu
// (mu is smooth on each panel), not from a quadrature per node.
ModelNodes sample_model(const Equilibrium& equilibrium, const PanelRule& panels) {
  const AgeModel& model = equilibrium.model();
  const Eigen::VectorXd& a = panels.nodes();
  ModelNodes m{sample(model.mortality, a),
               sample(model.output_weight, a),
               sample(model.birth_kernel, a),
               {},
               {}};
  m.survival = (-equilibrium.dilution() * a - panels.rule().cumulative(m.mortality)).array().exp();
  m.xstar = m.survival * (equilibrium.profile(0.0) / equilibrium.survival(0.0));
  return m;
}

// x*, then cos/sin pairs for the given roots (sigma + j omega = -s).
TrialFunctions equilibrium_modes(double dilution, const PanelRule& panels, const ModelNodes& model,
                                 const std::vector<Complex>& roots) {
  const Eigen::VectorXd& xstar = model.xstar;
  const Eigen::ArrayXd decay = dilution + model.mortality.array();  // -x*'/x*
  const Eigen::Index m = 1 + 2 * static_cast<Eigen::Index>(roots.size());
  TrialFunctions basis{Eigen::MatrixXd(panels.size(), m), Eigen::MatrixXd(panels.size(), m)};
  basis.value.col(0) = xstar;
  basis.slope.col(0) = -(decay * xstar.array()).matrix();
  for (std::size_t k = 0; k < roots.size(); ++k) {
    const double sigma = -roots[k].real(), omega = -roots[k].imag();
    // e^{(sigma + j omega) a} x* = (cos + j sin)(omega a) e^{sigma a} x*
    const Eigen::ArrayXcd wave = panels.exponential({sigma, omega}).array() * xstar.array();
    const Eigen::ArrayXd c = wave.real(), s = wave.imag();
    basis.value.col(1 + 2 * k) = c.matrix();
    basis.value.col(2 + 2 * k) = s.matrix();
    basis.slope.col(1 + 2 * k) = ((sigma - decay) * c - omega * s).matrix();
    basis.slope.col(2 + 2 * k) = ((sigma - decay) * s + omega * c).matrix();
  }
  return basis;
}

double weighted_norm(const PanelRule& panels, const Eigen::VectorXd& f) {
  return std::sqrt(panels.weights().dot(f.cwiseAbs2()));
}

// Biorthogonal coefficients c_s = <pi_s, x0> / <pi_s, phi_s>, phi_s = e^{-s a} x*,
// pi_s(a) = int_a^A k~(r) e^{-s r} dr * e^{s a} / S(a); as real weights on
// [x*, C_k, S_k]: c_0, 2 Re c_k, -2 Im c_k.
Eigen::VectorXd modal_coefficients(const PanelRule& panels, const ModelNodes& m,
                                   const Eigen::VectorXd& x0, const std::vector<Complex>& roots) {
  const Eigen::VectorXd kernel = m.kernel.cwiseProduct(m.survival);  // k~
  const Eigen::VectorXd& survival = m.survival;
  const Eigen::VectorXd& xstar = m.xstar;
  const Eigen::VectorXcd w = panels.weights().cast<Complex>();
  auto coefficient = [&](Complex s) {
    const Eigen::ArrayXcd shift = panels.exponential(-s).array();  // e^{-s a}
    const Eigen::VectorXcd tail =
        panels.tail_integral((kernel.cast<Complex>().array() * shift).matrix());
    const Eigen::ArrayXcd adjoint = tail.array() / (shift * survival.cast<Complex>().array());
    const Complex numerator = w.dot((adjoint * x0.cast<Complex>().array()).matrix());
    const Complex normaliser = w.dot((adjoint * shift * xstar.cast<Complex>().array()).matrix());
    return numerator / normaliser;
  };
  Eigen::VectorXd lambda0(1 + 2 * roots.size());
  lambda0(0) = coefficient(0.0).real();
  for (std::size_t k = 0; k < roots.size(); ++k) {
    const Complex c = coefficient(roots[k]);
    lambda0(1 + 2 * k) = 2.0 * c.real();
    lambda0(2 + 2 * k) = -2.0 * c.imag();
  }
  return lambda0;
}

template <class Matrix>
double condition_number(const Matrix& m) {
  const Eigen::VectorXd singular = m.jacobiSvd().singularValues();
  return singular(0) / singular(singular.size() - 1);
}

// The 2-norm condition number of an eigenvector matrix V of a real matrix, from a real
// matrix with the same singular values: a pair of conjugate columns [v, conj(v)] equals
// [sqrt2 Re v, sqrt2 Im v] U with the unitary U = [[1, 1], [j, -j]] / sqrt2. (Eigen stores
// a complex pair as adjacent conjugate columns; any other layout takes the complex SVD.)
double spectral_condition(const Eigen::MatrixXcd& vectors) {
  const Eigen::Index n = vectors.cols();
  Eigen::MatrixXd real(vectors.rows(), n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (vectors.col(j).imag().isZero(0.0)) {
      real.col(j) = vectors.col(j).real();
    } else if (j + 1 < n && vectors.col(j + 1) == vectors.col(j).conjugate()) {
      real.col(j) = std::sqrt(2.0) * vectors.col(j).real();
      real.col(j + 1) = std::sqrt(2.0) * vectors.col(j).imag();
      ++j;
    } else {
      return condition_number(vectors);
    }
  }
  return condition_number(real);
}

// A^T B for A, B with many rows and few columns, one (vectorised) dot product per entry:
// cheaper than Eigen's blocked product at these shapes (a few columns of 320 rows).
Eigen::MatrixXd inner_products(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd result(a.cols(), b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    for (Eigen::Index i = 0; i < a.cols(); ++i) result(i, j) = a.col(i).dot(b.col(j));
  return result;
}

// <f_i, f_j> = (W F)_i . F_j, symmetric: the lower triangle, mirrored.
Eigen::MatrixXd gram(const Eigen::VectorXd& weights, const Eigen::MatrixXd& f) {
  const Eigen::MatrixXd weighted = weights.asDiagonal() * f;
  Eigen::MatrixXd result(f.cols(), f.cols());
  for (Eigen::Index j = 0; j < f.cols(); ++j)
    for (Eigen::Index i = j; i < f.cols(); ++i)
      result(j, i) = result(i, j) = weighted.col(i).dot(f.col(j));
  return result;
}

// The extreme eigenvalues of D M D, D = diag(M)^{-1/2} (unit diagonal, so computed to
// about 1e-15 absolute).
struct ScaledSpectrum {
  double smallest = 0, largest = 0;
  double condition() const {
    return smallest > 0.0 ? largest / smallest : std::numeric_limits<double>::infinity();
  }
};

ScaledSpectrum scaled_spectrum(const Eigen::MatrixXd& mass) {
  const Eigen::VectorXd scale = mass.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = scale.asDiagonal() * mass * scale.asDiagonal();
  const Eigen::VectorXd values =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled, Eigen::EigenvaluesOnly).eigenvalues();
  return {values(0), values(values.size() - 1)};
}

// v^T A v for a small A, without temporaries (a product A v would allocate one).
double quadratic_form(const Eigen::MatrixXd& a, const Eigen::VectorXd& v) {
  double sum = 0;
  for (Eigen::Index j = 0; j < v.size(); ++j) sum += v(j) * a.col(j).dot(v);
  return sum;
}

// sqrt(v^T G v) for a Gram matrix G, clamped at 0 against rounding: the L2 norm of the
// function whose coefficients are v.
double gram_norm(const Eigen::MatrixXd& g, const Eigen::VectorXd& v) {
  return std::sqrt(std::max(0.0, quadratic_form(g, v)));
}

// e^{r_i t_k} at ascending times t_k. From an anchor t_a (a direct exponential),
//   e^{r_i t_k} = e^{r_i t_{k-1}} e^{r_i delta},   delta = t_{a+1} - t_a,
// as long as t_k lies within 4 ulp of t_a + (k - a) delta, and for at most 16 times: the
// phase then errs by |r_i| 4 ulp(t_k) plus 16 roundings, of the order of the rounding of
// r_i t_k itself. Elsewhere (an uneven step, the 17th time) it anchors again.
class PhaseSeries {
 public:
  explicit PhaseSeries(const Eigen::VectorXcd& rates) : rates_(rates) {}
  const Eigen::VectorXcd& at(double t) {
    constexpr int kRestart = 16;
    const double slack = 4.0 * std::numeric_limits<double>::epsilon() * std::abs(t);
    if (count_ == 1 && !(std::abs((t - anchor_) - delta_) <= slack)) {
      delta_ = t - anchor_;
      rotation_ = (rates_ * delta_).array().exp();
    }
    if (count_ >= 1 && count_ < kRestart && std::abs(t - (anchor_ + count_ * delta_)) <= slack) {
      phase_.array() *= rotation_.array();
      ++count_;
    } else {
      anchor_ = t;
      phase_ = (rates_ * t).array().exp();
      count_ = 1;
    }
    return phase_;
  }

 private:
  const Eigen::VectorXcd& rates_;
  Eigen::VectorXcd phase_, rotation_;
  double anchor_ = 0, delta_ = std::numeric_limits<double>::quiet_NaN();
  int count_ = 0;  // times since the anchor, itself included
};

}  // namespace

struct GalerkinPlant::Impl {
  GalerkinOptions options;
  double dilution = 0, horizon = 0;
  Eigen::MatrixXd mass, stiffness, dynamics;
  Eigen::VectorXd lambda0, output;
  bool diagonal = true;                // else matrix exponential per call
  Eigen::VectorXcd rates;              // nu_i - D*
  Eigen::MatrixXcd weight_modes;       // V diag(V^{-1} lambda0)
  Eigen::VectorXcd output_amplitudes;  // p^T weight_modes
  std::vector<GalerkinEigenvalue> eigenvalues;
  // Each warning keeps the numbers it reports and is worded at the first warnings() call
  // (formatting them costs more than the rest of a plant's set-up when nobody reads them).
  std::vector<std::function<std::string()>> pending_warnings;
  mutable std::once_flag worded;
  mutable std::vector<std::string> warnings;
  const std::vector<std::string>& warning_texts() const {
    std::call_once(worded, [this] {
      for (const auto& text : pending_warnings) warnings.push_back(text());
    });
    return warnings;
  }
  double representation_error = 0, invariance_defect = 0;

  // The residual Gram matrix G, built at the first residual asked for (a closed loop needs
  // none) from what assemble() keeps: phi, phi' + mu phi and the weights at the nodes.
  Eigen::MatrixXd trial_values, generator;
  Eigen::VectorXd node_weights;
  mutable std::once_flag gram_built;
  mutable Eigen::MatrixXd gram_matrix;
  const Eigen::MatrixXd& residual_gram() const {
    std::call_once(gram_built, [this] {
      Eigen::MatrixXd residual = generator;  // phi' + mu phi + phi K, column by column
      for (Eigen::Index j = 0; j < residual.cols(); ++j)
        for (Eigen::Index k = 0; k < trial_values.cols(); ++k)
          residual.col(j) += dynamics(k, j) * trial_values.col(k);
      gram_matrix = gram(node_weights, residual);
    });
    return gram_matrix;
  }

  // e^{-D* t} lambda_free(t) = Re V diag(V^{-1} lambda0) phase, phase_i = e^{(nu_i - D*) t}.
  Eigen::VectorXd modal_weights(const Eigen::VectorXcd& phase) const {
    return (weight_modes * phase).real();
  }
  Eigen::VectorXd weights(double t) const {
    if (!diagonal) return std::exp(-dilution * t) * ((dynamics * t).exp() * lambda0);
    return modal_weights((rates * t).array().exp().matrix());
  }
  // h(t) = Re sum_i b_i e^{r_i t} (b = output_amplitudes, r = rates): without
  // a complex exponential per call, from the Taylor table of tabulate().
  double modal_sum(double t) const {
    return (output_amplitudes.array() * (rates * t).array().exp()).sum().real();
  }
  double output_at(double t) const {
    if (!diagonal) return output.dot(weights(t));
    const long j = nearest_node(t * inverse_step);
    if (j < 0 || j >= table_points) return modal_sum(t);
    return taylor_polynomial(taylor.col(j).data(), t - j * table_step);
  }
  // sum_n c_n d^n by Estrin's scheme: four levels of independent products (pairs, then
  // powers d^2, d^4, d^8) instead of Horner's chain of 15 (the closed loop waits for h).
  static double taylor_polynomial(const double* c, double d) {
    static_assert(kTableOrder == 15, "the scheme is written for 16 coefficients");
    const double d2 = d * d, d4 = d2 * d2, d8 = d4 * d4;
    double pair[8], quad[4];
    for (int k = 0; k < 8; ++k) pair[k] = c[2 * k] + c[2 * k + 1] * d;
    for (int k = 0; k < 4; ++k) quad[k] = pair[2 * k] + pair[2 * k + 1] * d2;
    return (quad[0] + quad[1] * d4) + (quad[2] + quad[3] * d4) * d8;
  }
  void tabulate();

  // Taylor coefficients of h at t_j = j table_step: (n, j) = h^(n)(t_j) / n!.
  double table_step = 0, inverse_step = 0;  // 1 / table_step
  long table_points = 0;
  static constexpr int kTableOrder = 15;
  Eigen::Matrix<double, kTableOrder + 1, Eigen::Dynamic> taylor;  // column j: point t_j

  void build_paper(const PanelRule& panels, const TrialFunctions& modes, const Eigen::VectorXd& x0,
                   const Eigen::VectorXd& x0_slope, const std::string& x0_text,
                   TrialFunctions& basis);
  // M, the condition number of its diagonally scaled form, and that form's least eigenvalue.
  double set_mass(Eigen::MatrixXd m);
  double mass_condition = 0;
  // M (computed here unless build_paper() did), N, M^{-1}N and p; keeps phi and
  // phi' + mu phi for residual_gram().
  void assemble(const PanelRule& panels, TrialFunctions basis, const Eigen::VectorXd& mortality,
                const Eigen::VectorXd& weight);
  void diagonalise();
  void classify(const std::vector<Complex>& used, const std::vector<Complex>& all, bool with_x0);
};

// The paper basis [x0, modes], unless x0 lies in (or too close to) span{modes}. In the
// unit-diagonal D M D the Schur complement of the x0 entry is the squared relative L2
// distance d^2 of x0 from that span, and it is at least the smallest eigenvalue; so an
// eigenvalue above kClearlyIndependent (d > 1e-3, far above kDependenceTolerance) settles
// it without the least-squares fit.
void GalerkinPlant::Impl::build_paper(const PanelRule& panels, const TrialFunctions& modes,
                                      const Eigen::VectorXd& x0, const Eigen::VectorXd& x0_slope,
                                      const std::string& x0_text, TrialFunctions& basis) {
  constexpr double kClearlyIndependent = 1e-6;
  const Eigen::Index m = modes.value.cols();
  basis.value.resize(x0.size(), m + 1);
  basis.slope.resize(x0.size(), m + 1);
  basis.value << x0, modes.value;
  basis.slope << x0_slope, modes.slope;
  lambda0 = Eigen::VectorXd::Unit(m + 1, 0);
  if (set_mass(gram(panels.weights(), basis.value)) > kClearlyIndependent) return;
  // Distance of x0 from span{x*, pairs} in L2, by weighted least squares.
  const Eigen::VectorXd root_w = panels.weights().cwiseSqrt();
  const Eigen::MatrixXd design = root_w.asDiagonal() * modes.value;
  const Eigen::VectorXd target = root_w.asDiagonal() * x0;
  const Eigen::VectorXd c = design.colPivHouseholderQr().solve(target);
  const double distance = (target - design * c).norm() / target.norm();
  if (distance < kSpanTolerance) {
    basis = modes;
    lambda0 = c;
    set_mass(mass.bottomRightCorner(m, m));  // M of the modes alone
    pending_warnings.push_back([distance, n = c.size()] {
      return "initial profile lies in the span of x* and the cos/sin pairs (relative "
             "L2 distance " +
             format_number(distance) +
             "); phi1 = x0 would make M singular, so it is dropped and x0 is represented "
             "exactly by the other trial functions (N = " +
             std::to_string(n) + ")";
    });
    return;
  }
  if (distance < kDependenceTolerance)
    throw InputError("initial_profile", x0_text,
                     "is nearly a linear combination of x* and the cos/sin trial functions "
                     "(relative L2 distance " +
                         format_number(distance) +
                         "), so the paper basis (phi1 = x0) has an ill-conditioned M; use "
                         "\"simulation.basis\": \"modal\"");
}

double GalerkinPlant::Impl::set_mass(Eigen::MatrixXd m) {
  mass = std::move(m);
  const ScaledSpectrum spectrum = scaled_spectrum(mass);
  mass_condition = spectrum.condition();
  return spectrum.smallest;
}

void GalerkinPlant::Impl::assemble(const PanelRule& panels, TrialFunctions basis,
                                   const Eigen::VectorXd& mortality,
                                   const Eigen::VectorXd& weight) {
  const auto w = panels.weights().asDiagonal();
  const Eigen::MatrixXd weighted = w * basis.value;  // W phi
  if (mass.size() == 0) set_mass(gram(panels.weights(), basis.value));
  generator = basis.slope + mortality.asDiagonal() * basis.value;
  stiffness = -inner_products(weighted, generator);
  const double condition = mass_condition;
  if (!(condition < kMassConditionLimit))
    throw InputError("simulation.pairs", std::to_string(options.pairs),
                     "gives numerically dependent trial functions (condition number of the "
                     "diagonally scaled M: " +
                         format_number(condition) + "); use fewer pairs");
  dynamics = mass.llt().solve(stiffness);
  output.noalias() = weighted.transpose() * weight;
  trial_values = std::move(basis.value);
  node_weights = panels.weights();
}

void GalerkinPlant::Impl::diagonalise() {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(dynamics);
  if (solver.info() != Eigen::Success)
    throw NumericalError("galerkin: eigen-decomposition of M^{-1}N failed");
  const Eigen::MatrixXcd vectors = solver.eigenvectors();
  rates = solver.eigenvalues().array() - dilution;
  const double condition = spectral_condition(vectors);
  diagonal = std::isfinite(condition) && condition < kEigenvectorConditionLimit;
  const Eigen::VectorXcd modal = vectors.fullPivLu().solve(lambda0.cast<Complex>());
  weight_modes = vectors * modal.asDiagonal();
  output_amplitudes = weight_modes.transpose() * output.cast<Complex>();
  eigenvalues.clear();
  for (Complex nu : solver.eigenvalues()) eigenvalues.push_back({nu, false});
  std::sort(eigenvalues.begin(), eigenvalues.end(), [](const auto& x, const auto& y) {
    return x.value.real() != y.value.real() ? x.value.real() > y.value.real()
                                            : x.value.imag() > y.value.imag();
  });
}

// Around t_j, h(t_j + d) = sum_n d^n c_jn, |d| <= step / 2, with
//   c_jn = h^(n)(t_j) / n! = Re sum_i B_in e^{r_i t_j},   B_in = b_i r_i^n / n!,
// so a table point costs two real products per (mode, term) once B is known. A conjugate
// pair r_k = conj(r_i) (K is real) enters once, with b_i + conj(b_k) for b_i:
// Re(b_k r_k^n e^{r_k t}) = Re(conj(b_k) r_i^n e^{r_i t}). With step <= 1 / max|r_i|
// each term is below (1/2)^n / n! of the size of the modes, so order 15 leaves a
// truncation error below 3e-17 of it. e^{r_i t_j} advances by rotations e^{r_i step},
// restarted from a direct exponential every 8 points (rounding stays at a few ulp).
void GalerkinPlant::Impl::tabulate() {
  constexpr int kTerms = kTableOrder + 1, kRestart = 8;
  const double fastest = rates.cwiseAbs().maxCoeff();
  table_step = std::min(0.125, fastest > 0 ? 1.0 / fastest : 0.125);
  inverse_step = 1.0 / table_step;
  table_points = static_cast<long>(std::ceil(horizon / table_step)) + 2;
  std::vector<Complex> rate, amplitude;  // one entry per real mode or conjugate pair
  for (Eigen::Index i = 0; i < rates.size(); ++i) {
    rate.push_back(rates(i));
    amplitude.push_back(output_amplitudes(i));
    if (rates(i).imag() != 0.0 && i + 1 < rates.size() && rates(i + 1) == std::conj(rates(i)))
      amplitude.back() += std::conj(output_amplitudes(++i));
  }
  const Eigen::Index modes = static_cast<Eigen::Index>(rate.size());
  const Eigen::Map<const Eigen::ArrayXcd> r(rate.data(), modes);
  Eigen::Matrix<double, kTerms, Eigen::Dynamic> re(kTerms, modes), im(kTerms, modes);  // B
  for (Eigen::Index i = 0; i < modes; ++i) {
    Complex term = amplitude[i];
    for (int n = 0; n < kTerms; ++n) {
      re(n, i) = term.real();
      im(n, i) = term.imag();
      term *= r(i) * (1.0 / (n + 1));
    }
  }
  taylor.resize(kTerms, table_points);
  const Eigen::ArrayXcd rotation = (r * table_step).exp();
  Eigen::ArrayXcd phase(modes);  // e^{r_i t_j}, updated in place
  for (long j = 0; j < table_points; ++j) {
    if (j % kRestart == 0)
      phase = (r * (j * table_step)).exp();
    else
      phase *= rotation;
    Eigen::Matrix<double, kTerms, 1> c = Eigen::Matrix<double, kTerms, 1>::Zero();
    for (Eigen::Index i = 0; i < modes; ++i)
      c += re.col(i) * phase(i).real() - im.col(i) * phase(i).imag();
    taylor.col(j) = c;
  }
}

// Marks every eigenvalue that matches no D* + s (s = 0, the used roots and their
// conjugates) as spurious; warns about a slow or unstable spurious mode.
void GalerkinPlant::Impl::classify(const std::vector<Complex>& used,
                                   const std::vector<Complex>& all, bool with_x0) {
  std::vector<Complex> targets{dilution};
  for (Complex s : used) {
    targets.push_back(dilution + s);
    targets.push_back(dilution + std::conj(s));
  }
  std::vector<bool> claimed(eigenvalues.size(), false);
  for (Complex target : targets) {
    std::size_t best = 0;
    double distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < eigenvalues.size(); ++i)
      if (!claimed[i] && std::abs(eigenvalues[i].value - target) < distance) {
        best = i;
        distance = std::abs(eigenvalues[i].value - target);
      }
    if (!(distance < std::numeric_limits<double>::infinity())) continue;
    claimed[best] = true;
    if (distance > kMatchTolerance * (1.0 + std::abs(target)))
      pending_warnings.push_back([value = eigenvalues[best].value, target, distance] {
        return "eigenvalue " + describe(value) +
               " of M^{-1}N differs from D* + s = " + describe(target) + " by " +
               format_number(distance) +
               ": the quadrature does not resolve the trial functions; raise "
               "simulation.quadrature";
      });
  }
  for (std::size_t i = 0; i < eigenvalues.size(); ++i) {
    eigenvalues[i].spurious = !claimed[i];
    if (claimed[i]) continue;
    const Complex value = eigenvalues[i].value;
    const double rate = value.real() - dilution;
    auto what = [value, rate] {
      return "spurious eigenvalue " + describe(value) + " of M^{-1}N (from phi1 = x0; rate " +
             format_number(rate) + " in the frame scaled by e^{-D* t})";
    };
    if (rate > 0.0)
      pending_warnings.push_back([what] {
        return what() +
               " is unstable: the Galerkin output grows away from the true "
               "solution; use \"basis\": \"modal\" or the characteristics plant";
      });
    else if (!all.empty() && rate > all.front().real())
      pending_warnings.push_back([what, slowest = all.front()] {
        return what() + " decays slower than the slowest true mode s = " + describe(slowest) +
               ": the Galerkin transient is dominated by an artefact; use \"basis\": "
               "\"modal\" or the characteristics plant";
      });
  }
  if (with_x0) {
    const Eigen::Index m = dynamics.cols();
    const double scale = dynamics.cwiseAbs().maxCoeff();
    invariance_defect = m > 1 ? dynamics.row(0).tail(m - 1).cwiseAbs().maxCoeff() / scale : 0.0;
  }
}

GalerkinPlant::GalerkinPlant(const Equilibrium& equilibrium, const Spectrum& spectrum,
                             const AgeFunction& x0, double horizon,
                             const GalerkinOptions& options) {
  const std::vector<Complex> all = upper_roots(spectrum);
  validate(options, horizon, all.size());
  auto impl = std::make_shared<Impl>();
  impl->options = options;
  impl->dilution = equilibrium.dilution();
  impl->horizon = horizon;
  const std::vector<Complex> used(all.begin(), all.begin() + options.pairs);

  const AgeModel& model = equilibrium.model();
  std::vector<double> breakpoints = x0.breakpoints(0.0, model.age_max);
  for (const double b : yieldtrack::breakpoints(model)) breakpoints.push_back(b);
  const PanelRule panels(0.0, model.age_max, options.quadrature_panels, options.quadrature_points,
                         breakpoints);
  const ModelNodes nodes = sample_model(equilibrium, panels);
  const Eigen::VectorXd initial = sample(x0, panels.nodes());
  if (!initial.allFinite())
    throw InputError("initial_profile", x0.description(), "is not finite on [0, A]");
  if (!(weighted_norm(panels, initial) > 0.0))
    throw InputError("initial_profile", x0.description(), "is zero on [0, A]; A3 needs x0 > 0");

  const double boundary = x0(0.0);
  const double births = panels.weights().dot(initial.cwiseProduct(nodes.kernel));
  if (std::abs(boundary - births) >
      kCompatibilityTolerance * std::max(std::abs(boundary), std::abs(births)))
    impl->pending_warnings.push_back([boundary, births] {
      return "initial profile violates the boundary condition (A3): x0(0) = " +
             format_number(boundary) + " but <k, x0> = " + format_number(births);
    });

  const TrialFunctions modes = equilibrium_modes(impl->dilution, panels, nodes, used);
  TrialFunctions basis;
  if (options.basis == "paper") {
    impl->build_paper(panels, modes, initial, panels.derivative(initial), x0.description(), basis);
  } else {
    basis = modes;
    impl->lambda0 = modal_coefficients(panels, nodes, initial, used);
  }
  impl->representation_error =
      weighted_norm(panels, initial - basis.value * impl->lambda0) / weighted_norm(panels, initial);
  const bool with_x0 = basis.value.cols() == modes.value.cols() + 1;
  impl->assemble(panels, std::move(basis), nodes.mortality, nodes.weight);
  impl->diagonalise();
  impl->classify(used, all, with_x0);
  if (impl->diagonal) impl->tabulate();
  if (!std::isfinite(impl->output_at(horizon)))
    throw NumericalError("galerkin: the free output is not finite at the horizon t = " +
                         format_number(horizon));
  impl_ = std::move(impl);
}

double GalerkinPlant::scaling_dilution() const { return impl_->dilution; }
double GalerkinPlant::free_output(double t) const { return impl_->output_at(t); }
double GalerkinPlant::horizon() const { return impl_->horizon; }

double GalerkinPlant::free_residual(double t) const {
  return gram_norm(impl_->residual_gram(), impl_->weights(t));
}

double GalerkinPlant::free_residual_relative(double t) const {
  const Eigen::VectorXd lambda = impl_->weights(t);
  return gram_norm(impl_->residual_gram(), lambda) / gram_norm(impl_->mass, lambda);
}

GalerkinPlant::ResidualSeries GalerkinPlant::free_residuals(
    const std::vector<double>& times) const {
  const Impl& plant = *impl_;
  const Eigen::MatrixXd& gram = plant.residual_gram();
  PhaseSeries phases(plant.rates);
  ResidualSeries out;
  out.absolute.reserve(times.size());
  out.relative.reserve(times.size());
  for (double t : times) {
    const Eigen::VectorXd lambda =
        plant.diagonal ? plant.modal_weights(phases.at(t)) : plant.weights(t);
    const double residual = gram_norm(gram, lambda);
    out.absolute.push_back(residual);
    out.relative.push_back(residual / gram_norm(plant.mass, lambda));
  }
  return out;
}

const std::vector<GalerkinEigenvalue>& GalerkinPlant::eigenvalues() const {
  return impl_->eigenvalues;
}
const std::vector<std::string>& GalerkinPlant::warnings() const { return impl_->warning_texts(); }
const GalerkinOptions& GalerkinPlant::options() const { return impl_->options; }
int GalerkinPlant::dimension() const { return static_cast<int>(impl_->lambda0.size()); }
const Eigen::MatrixXd& GalerkinPlant::mass() const { return impl_->mass; }
const Eigen::MatrixXd& GalerkinPlant::stiffness() const { return impl_->stiffness; }
const Eigen::VectorXd& GalerkinPlant::initial_weights() const { return impl_->lambda0; }
const Eigen::VectorXd& GalerkinPlant::output_weights() const { return impl_->output; }
Eigen::VectorXd GalerkinPlant::weights(double t) const { return impl_->weights(t); }
double GalerkinPlant::initial_representation_error() const { return impl_->representation_error; }
double GalerkinPlant::invariance_defect() const { return impl_->invariance_defect; }

}  // namespace yieldtrack
