// A B-spline basis apart from its coefficients (like Drake's math::BsplineBasis):
// degree k, the full de Boor knot vector t_0 <= ... <= t_{N+k}, and the N
// basis functions B_{i,k} of the Cox-de Boor recursion, on the base interval
// [t_k, t_N] = [0, T].
//
// A spline s = sum_i c_i B_{i,k} has the derivative
//   s' = sum_{i=1}^{N-1} k (c_i - c_{i-1}) / (t_{i+k} - t_i) B_{i,k-1}
// on the knots t_1..t_{N+k-1}: a B-spline of degree k-1 whose coefficients are
// a linear map of c. derivative_map(r) is that map for the r-th derivative, so
// bounds on v', v'' are linear constraints on c, and by the convex-hull
// property (a B-spline lies between its smallest and largest coefficient)
// they hold for every t, not only at samples.
//
// Two variants, both with `intervals` equal knot spans on [0, T]:
//   clamped   end knots repeated k+1 times; the parameters are the N = intervals + k
//             de Boor coefficients; s(0) = c_0, s(T) = c_{N-1}.
//   periodic  knots t_j = (j - k) T / intervals, j = 0..intervals + 2k, and
//             N = intervals + k de Boor coefficients of which the last k repeat the
//             first k (c_{j + intervals} = c_j); the parameters are the first
//             `intervals` of them. This is exactly scipy.interpolate.BSpline(t, c, k,
//             extrapolate='periodic') with base interval [t_k, t_N] = [0, T].
// Parameters p (size P) expand to de Boor coefficients c = E p (expansion()).
//
// Thread safety: BsplineBasis is immutable after construction; safe to share between threads.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <stdexcept>
#include <vector>

namespace yieldtrack {

class BsplineBasis {
 public:
  static BsplineBasis clamped(int degree, int intervals, double period_or_end);
  static BsplineBasis periodic(int degree, int intervals, double period);

  int degree() const { return degree_; }
  int intervals() const { return intervals_; }
  bool is_periodic() const { return periodic_; }
  double domain_end() const { return end_; }               // T; the domain is [0, T]
  const Eigen::VectorXd& knots() const { return knots_; }  // full de Boor vector
  int num_basis() const { return static_cast<int>(knots_.size()) - degree_ - 1; }  // N
  int num_parameters() const;                                                      // P
  std::vector<double> breakpoints() const;  // the distinct knots in [0, T], ascending

  // c = E p: de Boor coefficients (N) from parameters (P).
  const Eigen::SparseMatrix<double>& expansion() const { return expansion_; }

  // The r-th derivative of every parameter's basis function at t (size P):
  // s^(r)(t) = basis_values(t, r).dot(p). t is taken modulo T for periodic
  // bases and must lie in [0, T] for clamped ones (InputError otherwise).
  Eigen::VectorXd basis_values(double t, int derivative = 0) const;
  double evaluate(const Eigen::VectorXd& parameters, double t, int derivative = 0) const;

  // The de Boor coefficients of s^(r) for parameters p (size N - r; the map of
  // derivative_knots), and s^(r)(t) from them: the k + 1 - r basis functions
  // that are nonzero at t, without allocating. For a spline evaluated many
  // times (a planned reference) the coefficients are computed once.
  Eigen::VectorXd derivative_coefficients(const Eigen::VectorXd& parameters, int derivative) const;
  double evaluate_coefficients(const Eigen::VectorXd& coefficients, double t, int derivative) const;

  // The coefficients of s^(r) (a B-spline of degree k - r on the knots
  // t_r..t_{N+k-r}) as a linear map of the parameters. Rows: all N - r
  // coefficients (clamped) or the `intervals` distinct ones (periodic; the
  // others repeat them). Their min/max bound s^(r) on [0, T] (convex hull).
  Eigen::SparseMatrix<double> derivative_map(int derivative) const;
  // The de Boor form of s^(r): knots t_r..t_{N+k-r}, and the map N -> N - r.
  Eigen::VectorXd derivative_knots(int derivative) const;
  Eigen::SparseMatrix<double> full_derivative_map(int derivative) const;

  // The knot span index j with t_j <= t < t_{j+1} inside [t_k, t_N] (the
  // last non-empty span at t = T). t must already be in [0, T].
  int span(double t) const;

  // All values B_{i,k}(t), i = 0..N-1, of a general knot vector
  // (Cox-de Boor, The NURBS Book A2.2); t in [t_k, t_N].
  static Eigen::VectorXd de_boor_values(const Eigen::VectorXd& knots, int degree, double t);

 private:
  BsplineBasis(int degree, int intervals, double end, bool periodic, Eigen::VectorXd knots);
  double reduce(double t) const;  // into [0, T]
  // The span j of t on `knots` and the degree + 1 values B_{j-degree..j}(t)
  // into local (left, right: scratch of the same size).
  static int local_basis(const Eigen::VectorXd& knots, int degree, double t, double* local,
                         double* left, double* right);

  int degree_ = 3;
  int intervals_ = 1;
  double end_ = 1.0;
  bool periodic_ = false;
  Eigen::VectorXd knots_;
  Eigen::SparseMatrix<double> expansion_;
  std::vector<Eigen::VectorXd> derivative_knots_;            // r = 0..k
  std::vector<Eigen::SparseMatrix<double>> parameter_maps_;  // (N - r) x P, r = 0..k
};

}  // namespace yieldtrack
