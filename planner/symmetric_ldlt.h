// LDL^T of a symmetric indefinite matrix with Bunch-Kaufman pivoting.
//
//   A = P_1 L_1 P_2 L_2 ... D ... L_2^T P_2 L_1^T P_1   (P_k symmetric interchanges,
//                                                        L_k unit lower, D block diagonal)
// D has 1x1 and 2x2 blocks. A 1x1 pivot a_kk is taken when
// |a_kk| >= alpha max_i |a_ik| (alpha = (1 + sqrt 17) / 8, which bounds the
// growth of the entries), otherwise the largest entry of the column decides
// between a 1x1 pivot after an interchange and a 2x2 pivot (Bunch and Kaufman
// 1977; the unblocked algorithm of LAPACK's dsytf2, lower triangle). By
// Sylvester's law of inertia A and D have the same numbers of positive,
// negative and zero eigenvalues, and D's are read off its blocks: the
// interior-point method needs exactly this count (planner/dense_kkt.h).
//
// Thread safety: an object is used by one thread at a time; distinct objects
// are independent.
#ifndef YIELDTRACK_PLANNER_SYMMETRIC_LDLT_H
#define YIELDTRACK_PLANNER_SYMMETRIC_LDLT_H

#include <Eigen/Core>
#include <vector>

namespace yieldtrack {

class SymmetricLdlt {
 public:
  // Factorises A, of which only the lower triangle is read (A is taken by
  // value: pass it with std::move to factorise in its storage). Returns false
  // when a column of the remaining matrix is exactly zero or not finite (A
  // singular); the object then holds no usable factorisation.
  bool factorise(Eigen::MatrixXd a);

  // Negative eigenvalues of A (after a successful factorise()).
  int negative_eigenvalues() const { return negative_; }

  // x = A^{-1} b in place.
  void solve_in_place(double* b) const;

 private:
  struct Step {
    int size;  // 1 or 2: the block of D that starts here
    int swap;  // the row interchanged with this step's last row (itself: none)
  };
  void interchange(int k, int last, int other);
  void eliminate_1x1(int k);
  void eliminate_2x2(int k);

  Eigen::MatrixXd f_;  // L below the diagonal, D on it (and on its subdiagonal for 2x2)
  std::vector<Step> steps_;
  int negative_ = 0;
};

}  // namespace yieldtrack

#endif  // YIELDTRACK_PLANNER_SYMMETRIC_LDLT_H
