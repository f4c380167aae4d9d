// Ipopt's KKT systems factorised dense when they are small (Ipopt module only).
//
// Ipopt solves every Newton step through the augmented system
//   K = [W + Sigma + delta_w I, J^T; J, -delta_c I]
// and needs, besides the solution, the inertia of K: the number of negative
// eigenvalues must equal the number of constraints, else Ipopt raises delta_w
// (inertia correction). Ipopt 3.11 reaches MUMPS through its C entry point
// dmumps_c; for the tens to a hundred unknowns of a plan, MUMPS's fixed cost per
// call (about 0.3 M instructions of bookkeeping) is larger than the
// factorisation. The module is linked with --wrap=dmumps_c (CMakeLists.txt),
// and its dmumps_c factorises systems of at most `limit` unknowns itself:
//   S K S = P L D L^T P^T   (Bunch-Kaufman pivoting, planner/symmetric_ldlt.h),
// S diagonal powers of two that equilibrate the rows (Ruiz), so that scaling
// rounds nothing; by Sylvester's law of inertia K, S K S and D have the same
// inertia, counted from D's 1x1 and 2x2 blocks. Larger systems, and any MUMPS
// feature Ipopt asks for beyond factorise-and-solve (null-pivot detection),
// go to MUMPS unchanged.
//
// Thread safety: the limit and the counters are per thread (each solve runs on
// one thread); the factorisations are kept per MUMPS instance under a lock.
#ifndef YIELDTRACK_PLANNER_DENSE_KKT_H
#define YIELDTRACK_PLANNER_DENSE_KKT_H

namespace yieldtrack {

struct KktFactorisationCounts {
  int dense = 0;  // factorisations done by dsytrf
  int mumps = 0;  // factorisations handed to MUMPS
};

// For the Ipopt solves that start on this thread while it lives: KKT systems of
// at most `limit` unknowns are factorised dense (0: every system goes to MUMPS);
// counts() tells how many factorisations each way took since the scope opened.
class DenseKktScope {
 public:
  explicit DenseKktScope(int limit);
  ~DenseKktScope();
  DenseKktScope(const DenseKktScope&) = delete;
  DenseKktScope& operator=(const DenseKktScope&) = delete;
  KktFactorisationCounts counts() const;

 private:
  int previous_limit_;
};

}  // namespace yieldtrack

#endif  // YIELDTRACK_PLANNER_DENSE_KKT_H
