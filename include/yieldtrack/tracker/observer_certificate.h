// The observer part of the certificate: Lemma 2 (lem:J(e)) and its proof
// in the Appendix.
//
// The observer error e = z - [eta, D*] obeys (e(t)_dot)
//   e' = L e + l delta,   L = [[-l1, 1], [-l2, 0]],  l = [l1, l2].
// With J(e) = e^T P e (def_J(e)) and
//   P  = [[1, -p1/2], [-p1/2, p2]],
//   P~ = [[2 l1 - l2 p1, l2 p2 - l1 p1/2 - 1], [l2 p2 - l1 p1/2 - 1, p1]]
// one has L^T P + P L = -P~ exactly, so (dJdt_1)
//   dJ/dt = -e^T P~ e + delta l^T (P + P^T) e,
// and Young's inequality gives (dJ/dt):  dJ/dt <= -2 beta1 J + beta2 delta^2,
//   beta1 = K~1 / (4 K2),
//   beta2 = ((2 l1 - l2 p1)^2 + (l1 p1 - 2 l2 p2)^2) / (2 K~1) = |2 P l|^2 / (2 K~1),
// with K1 <= K2 the eigenvalues of P (estimate_e2) and K~1 the smallest of P~.
// P and P~ are positive definite exactly when (ineq_p12) holds:
//   (2 + l1 p1 - 2 l2 p2)^2 < 8 l1 p1 - 4 l2 p1^2   and   p1^2 < 4 p2.
// The first inequality says p1 in (0, 2 l1 / l2) and p2 in an explicit
// interval around (2 + l1 p1) / (2 l2); optimise_observer() maximises beta1
// over that bounded set.
//
// beta1 is quasi-concave there: lambda_min(P~) is concave and lambda_max(P)
// = K2 convex in (p1, p2) (extreme eigenvalues of matrices affine in them),
// so {beta1 >= t} = {lambda_min(P~) - 4 t K2 >= 0} is convex. A point p* with
// beta1(p*) = t* is therefore the global maximiser exactly when it maximises
// the concave phi = lambda_min(P~) - 4 t* K2, i.e. when 0 is a supergradient
// of phi at p*. The candidate is the point where P~ = p1 I (equal diagonal,
// zero off-diagonal), p1 = 2 l1 / (1 + l2), p2 = (1 + l1 p1 / 2) / l2, where
// both kinks of lambda_min(P~) meet: there its supergradients are
// (<U, dP~/dp1>, <U, dP~/dp2>) over U >= 0 with trace 1, K2 is smooth, and
// the two equations <U, dP~/dp_i> = 4 t* dK2/dp_i fix U; p* is optimal iff
// that U is positive semidefinite (checked with a margin of 1e-12 on its
// smallest eigenvalue). It holds for the paper's gains and across the gains
// the tests try (1e-3 to 1e3), except where U is singular to rounding
// (l1 = 1000, l2 = 0.001); where it is not shown (or the point is not
// admissible), a grid and NLopt LN_COBYLA search instead.
//
// Thread safety: the functions keep no state (their NLopt optimisers are local to each call) and
// are safe to call from any thread.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace yieldtrack {

struct ObserverAnalysis {
  double l1 = 0, l2 = 0;  // observer gains
  double p1 = 0, p2 = 0;  // analysis parameters of J
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d P_tilde = Eigen::Matrix2d::Zero();
  double K1 = 0, K2 = 0;        // eigenvalues of P, K1 <= K2 (estimate_e2)
  double K1_tilde = 0;          // smallest eigenvalue of P~
  double beta1 = 0, beta2 = 0;  // (dJ/dt)
  bool feasible = false;        // (ineq_p12) holds for (l1, l2, p1, p2)
};

// L = [[-l1, 1], [-l2, 0]], the observer matrix of (z_dot) and (e(t)_dot).
Eigen::Matrix2d observer_matrix(double l1, double l2);

// The two margins of (ineq_p12); both positive iff it holds:
//   first  = 8 l1 p1 - 4 l2 p1^2 - (2 + l1 p1 - 2 l2 p2)^2,   second = 4 p2 - p1^2.
Eigen::Vector2d observer_feasibility_margins(double l1, double l2, double p1, double p2);

// P, P~, K1, K2, K~1, beta1, beta2 for given gains and (p1, p2). beta1 and
// beta2 are only meaningful when `feasible`.
ObserverAnalysis analyse_observer(double l1, double l2, double p1, double p2);

struct ObserverOptimisationOptions {
  int grid = 24;   // grid per direction for the starting points
  int starts = 4;  // local NLopt runs from the best grid points
  double relative_tolerance = 1e-12;
  int max_evaluations = 2000;     // per local run
  double boundary_margin = 1e-9;  // relative distance kept from p1^2 = 4 p2
  bool scalar_point = true;       // try the point where P~ = p1 I first (false: search only)
};

struct ObserverOptimum {
  bool feasible = false;  // some (p1, p2) satisfies (ineq_p12) for these gains
  std::string message;    // why not, when infeasible
  ObserverAnalysis best;  // maximiser of beta1 (when feasible)
  // `best` is the point where P~ = p1 I and its optimality condition holds
  // (the global maximum); false: the best point the numerical search found.
  bool proven_optimal = false;
  int evaluations = 0;  // of beta1: 1 for the proven point
};

// Maximises beta1 = K~1/(4 K2) over (p1, p2) subject to (ineq_p12): the
// point where P~ = p1 I when its optimality condition holds (above); else a
// grid over the bounded feasible set for starting points, then NLopt
// LN_COBYLA (p1^2 < 4 p2 as an inequality constraint) from the best ones.
ObserverOptimum optimise_observer(double l1, double l2,
                                  const ObserverOptimisationOptions& options = {});

}  // namespace yieldtrack
