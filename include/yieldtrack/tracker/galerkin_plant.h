// The paper's Galerkin simulation scheme (section 6), as a FactoredPlant.
//
// Trial functions phi (basis "paper"): phi1 = x0, phi2 = x*, then pairs
//   cos(omega_k a) e^{sigma_k a} x*(a), sin(omega_k a) e^{sigma_k a} x*(a)
// with sigma_k + j omega_k = -s_k for the non-zero characteristic roots s_k
// (docs/equations.md). Weak form: M = <phi, phi^T>, N = -<phi, phi'^T + mu phi^T>,
//   lambda' = (M^{-1} N - I D) lambda  (lambda_dot),
// so lambda(t) = exp(-int D) exp(M^{-1}N t) lambda0: the input commutes with
// everything and h(t) = e^{-D* t} p^T exp(M^{-1}N t) lambda0.
// The residual R(a,t) = phi'^T lambda + phi^T M^{-1}N lambda + mu phi^T lambda
// does not depend on D either: r(t) = exp(-int_0^t D) r_free(t).
//
// phi1 = x0 adds one eigenvalue of M^{-1}N that matches no characteristic root
// (docs/galerkin.md); it is reported and flagged. Basis "modal": x* and the pairs only,
// x0 entering through the adjoint (biorthogonal) projection, so the x*
// coefficient is exactly Pi(x0) and no spurious eigenvalue appears.
//
// Thread safety: immutable after construction (the warnings' text and the residual's Gram
// matrix are made once, under std::call_once, at the first warnings() and the first residual
// call); one plant may drive any number of closed loops on different threads at once.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/plant.h>

namespace yieldtrack {

struct GalerkinOptions {
  std::string basis = "paper";  // "paper" or "modal"
  int pairs = 2;                // number of cos/sin pairs (N = 2 + 2*pairs for "paper")
  int quadrature_panels = 16;   // Gauss-Legendre panels on [0, A] (split at breakpoints)
  int quadrature_points = 20;   // nodes per panel
};

struct GalerkinEigenvalue {
  std::complex<double> value;  // eigenvalue of M^{-1}N (unscaled frame, D = 0)
  bool spurious = false;       // matches no characteristic root (comes from phi1 = x0)
};

class GalerkinPlant : public FactoredPlant {
 public:
  // `equilibrium` and `spectrum` belong to the plant model; x0 must satisfy A3
  // (a violated boundary condition x0(0) = <k, x0> is reported in warnings()).
  // Throws InputError if there are fewer non-zero roots than `pairs`, or the basis
  // is unknown, or M is singular (x0 linearly dependent on the other trial functions).
  // Exception: for basis "paper", an x0 that lies in the span of x* and the pairs
  // (to 1e-8 relative in L2, e.g. x0 = c x*) is represented exactly by them;
  // phi1 is then dropped and a warning says so. An x0 only close to that span
  // (M ill-conditioned) is an InputError suggesting basis "modal".
  GalerkinPlant(const Equilibrium& equilibrium, const Spectrum& spectrum, const AgeFunction& x0,
                double horizon, const GalerkinOptions& options = {});

  std::string name() const override { return "galerkin"; }
  double scaling_dilution() const override;
  double free_output(double t) const override;  // h(t) = e^{-D* t} p^T lambda_free(t)
  double horizon() const override;

  // L2 norm of the residual for D = 0, scaled by e^{-D* t}; the closed loop
  // multiplies by exp(-int_0^t (D - D*)). Also relative to ||x~[t]||_2.
  double free_residual(double t) const;
  double free_residual_relative(double t) const;
  // Both at ascending times (a closed loop's output times): the same values, to rounding
  // (about 1e-13 relative), with e^{(nu_i - D*) t} advanced by products on an evenly
  // spaced stretch of times instead of N complex exponentials per time.
  struct ResidualSeries {
    std::vector<double> absolute, relative;  // free_residual, free_residual_relative
  };
  ResidualSeries free_residuals(const std::vector<double>& times) const;

  const std::vector<GalerkinEigenvalue>& eigenvalues() const;
  // Non-empty when the spurious eigenvalue is slower than the slowest true mode
  // (other than s = 0), or unstable in the frame scaled by e^{-D* t}.
  const std::vector<std::string>& warnings() const;
  const GalerkinOptions& options() const;

  // Diagnostics and the discrete system (trial functions in the order of the
  // header comment; for "paper" with phi1 dropped, as for "modal").
  int dimension() const;                           // N
  const Eigen::MatrixXd& mass() const;             // M
  const Eigen::MatrixXd& stiffness() const;        // N (the matrix)
  const Eigen::VectorXd& initial_weights() const;  // lambda0
  const Eigen::VectorXd& output_weights() const;   // p_i = <p, phi_i>
  Eigen::VectorXd weights(double t) const;         // e^{-D* t} lambda_free(t)
  // ||x0 - phi^T lambda0||_2 / ||x0||_2: 0 for "paper", the truncation of the
  // modal series at t = 0 for "modal".
  double initial_representation_error() const;
  // max_j |(M^{-1}N)_{1j}| / max |M^{-1}N| over the columns of x* and the pairs
  // ("paper" basis only, else 0): their span is invariant, so this is ~1e-14.
  double invariance_defect() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace yieldtrack
