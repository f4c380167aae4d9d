// The exact plant, via the delay model (Proposition 1 of the paper):
//   psi(t) = int_0^A k~(a) psi(t - a) da,   psi(-a) = psi0(a)        (IDE_psi)
//   psi0(a) = x0(a) / (x*(a) Pi(x0)) - 1                               (IC_etapsi)
//   h(t) = e^{-D* t} <p, u[t]> = Pi(x0) (1 + int_0^A g(a) psi(t - a) da)
// so that for any input y(t) = exp(-int_0^t (D - D*)) h(t) (y_psieta) and
//   x(a,t) = x*(a) Pi(x0) exp(int_0^t (D* - D)) (1 + psi(t - a))    (x_psieta).
//
// Numerics: a uniform grid t_n = n dt with dt = A/m. Each integral is split
// at a = t (where the history switches from psi0, known in closed form, to
// computed psi) into panels of width dt, each integrated by Gauss-Legendre;
// computed psi is evaluated inside a panel by Lagrange interpolation of
// degree p on grid values whose stencil never crosses t = 0 or t = A (where
// psi and h lose smoothness). Stencils that would need values not yet known
// are closed by solving the first p steps of each segment as one linear
// block. Segments end at t = j A and, when the grid hits them, at t = j A - e
// for the breakpoints e of x0 (e.g. make_compatible's bump edge). Designed order p + 1 in dt (8 by
// default); see the convergence test. h between grid points is interpolated the same way, the
// polynomial of each grid interval stored by its coefficients (one Horner evaluation per h(t)).
//
// Cost: the Gauss points of a panel are collapsed once into weights per (panel,
// stencil offset); a row of the discrete equation depends on n only through the
// stencil offsets of its panels, so each distinct row is assembled once and then
// applied as one dot product over its m + 2p - 1 coefficients.
//
// Thread safety: immutable after construction; one plant may drive any number of closed loops on
// different threads at once.
#pragma once

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <yieldtrack/model/age_function.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/tracker/plant.h>

namespace yieldtrack {

struct CharacteristicsOptions {
  // Grid steps per unit of age: dt = A / ceil(A * this). Unset: 64 steps
  // across [0, A] (32 per unit on the paper's A = 2), whatever the unit of age.
  std::optional<double> steps_per_unit_age;
  int degree = 7;        // interpolation degree p (designed order p + 1)
  int gauss_points = 8;  // per panel
};

// The steps per unit of age the plant uses for these options on ages [0, A].
double resolved_steps_per_unit_age(const CharacteristicsOptions& options, double age_max);

class CharacteristicsPlant : public FactoredPlant {
 public:
  // `equilibrium` belongs to the simulated (plant) model; x0 should satisfy A3
  // (the caller checks it). InputError if Pi(x0) <= 0 or options are invalid.
  CharacteristicsPlant(const Equilibrium& equilibrium, const AgeFunction& x0, double horizon,
                       const CharacteristicsOptions& options = {});

  std::string name() const override { return "characteristics"; }
  double scaling_dilution() const override { return dilution_; }
  double free_output(double t) const override;  // h(t)
  double horizon() const override { return horizon_; }

  double psi(double tau) const;                              // tau in [-A, horizon]
  double initial_projection() const { return projection_; }  // Pi(x0)
  double time_step() const { return dt_; }
  int steps_per_age() const { return m_; }

 private:
  // Rows of the discrete equation for one kernel, relative to their node n:
  // coefficient of psi_{n+e} at index e + m + p - 1, e in [-(m + p - 1), p - 1].
  class RowCache;
  void find_segments(const AgeFunction& x0);
  void precompute_panels(const Equilibrium& equilibrium, const AgeFunction& x0);
  void precompute_stencils();
  void solve();  // psi on the grid, then h
  void solve_renewal(RowCache& rows);
  void compute_output(RowCache& rows);
  void precompute_output_polynomials();  // h_coefficients_ from h_ and the stencils
  // Constant part (psi0 history) of int_0^A kernel psi(t_n - a) da.
  double history_integral(const std::vector<double>& kernel, int n) const;
  double interpolate(const std::vector<double>& values, double t) const;

  double age_max_ = 0, dilution_ = 0, horizon_ = 0, projection_ = 0, dt_ = 0, inverse_dt_ = 0;
  int m_ = 0, p_ = 0, q_ = 0, nodes_ = 0;
  AgeFunction x0_;
  std::shared_ptr<const Equilibrium> equilibrium_;
  std::vector<double> gauss_x_, gauss_w_;
  std::vector<double> kernel_, output_kernel_, psi0_, profile_;  // at panel Gauss nodes
  std::vector<double> lagrange_scale_;                           // 1 / prod_{s != r} (r - s)
  std::vector<double> lagrange_;  // [offset][k][r]: weights at node k of interval `offset`
  std::vector<int> boundaries_;   // segment ends (grid nodes), 0 first, nodes_ last
  std::vector<int> start_;        // interpolation stencil start of each grid interval
  std::vector<double> psi_, h_;   // at grid nodes 0..nodes_
  // The interpolant of h on grid interval i as sum_k c_k u^k, u = t/dt - i - 1/2
  // (the same polynomial as the stencil's Lagrange form, evaluated by Horner).
  std::vector<double> h_coefficients_;
};

}  // namespace yieldtrack
