#include "planner/symmetric_ldlt.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace yieldtrack {

namespace {

constexpr double kAlpha = 0.6403882032022076;  // (1 + sqrt 17) / 8

}  // namespace

bool SymmetricLdlt::factorise(Eigen::MatrixXd a) {
  f_ = std::move(a);
  steps_.clear();
  negative_ = 0;
  const int n = static_cast<int>(f_.rows());
  for (int k = 0; k < n;) {
    // The largest entry below the diagonal of column k, at row imax.
    const double diagonal = std::abs(f_(k, k));
    Eigen::Index below = 0;
    const double colmax = k + 1 < n ? f_.col(k).tail(n - k - 1).cwiseAbs().maxCoeff(&below) : 0.0;
    const int imax = k + 1 + static_cast<int>(below);
    if (!(std::max(diagonal, colmax) > 0) || !std::isfinite(diagonal + colmax)) return false;
    int size = 1, swap = k;
    if (diagonal < kAlpha * colmax) {
      // The largest off-diagonal entry of row (and column) imax.
      double rowmax = f_.row(imax).segment(k, imax - k).cwiseAbs().maxCoeff();
      if (imax + 1 < n)
        rowmax = std::max(rowmax, f_.col(imax).tail(n - imax - 1).cwiseAbs().maxCoeff());
      if (diagonal >= kAlpha * colmax * (colmax / rowmax)) {
        swap = k;
      } else if (std::abs(f_(imax, imax)) >= kAlpha * rowmax) {
        swap = imax;
      } else {
        swap = imax, size = 2;
      }
    }
    const int last = k + size - 1;
    if (swap != last) interchange(k, last, swap);
    if (size == 1) {
      negative_ += f_(k, k) < 0;
      eliminate_1x1(k);
    } else {
      const double determinant = f_(k, k) * f_(k + 1, k + 1) - f_(k + 1, k) * f_(k + 1, k);
      if (!(std::abs(determinant) > 0)) return false;
      negative_ += determinant < 0 ? 1 : (f_(k, k) < 0 ? 2 : 0);
      eliminate_2x2(k);
    }
    steps_.push_back({size, swap});
    k += size;
  }
  return true;
}

// Rows and columns `last` and `other` (> last) of the trailing matrix from k
// exchanged, in the lower triangle; a 2x2 step (last = k + 1) also exchanges
// the two entries of its first column.
void SymmetricLdlt::interchange(int k, int last, int other) {
  const int n = static_cast<int>(f_.rows());
  if (other + 1 < n) f_.col(last).tail(n - other - 1).swap(f_.col(other).tail(n - other - 1));
  for (int j = last + 1; j < other; ++j) std::swap(f_(j, last), f_(other, j));
  std::swap(f_(last, last), f_(other, other));
  if (last == k + 1) std::swap(f_(k + 1, k), f_(other, k));
}

// A(k+1:, k+1:) -= a a^T / a_kk with a = A(k+1:, k); then L(k+1:, k) = a / a_kk.
void SymmetricLdlt::eliminate_1x1(int k) {
  const int n = static_cast<int>(f_.rows());
  const double inverse = 1.0 / f_(k, k);
  for (int j = k + 1; j < n; ++j)
    if (f_(j, k) != 0)  // a KKT system's columns are mostly zero
      f_.col(j).segment(j, n - j) -= (inverse * f_(j, k)) * f_.col(k).segment(j, n - j);
  f_.col(k).tail(n - k - 1) *= inverse;
}

// A(k+2:, k+2:) -= W D^{-1} W^T with W = A(k+2:, k:k+1), D = A(k:k+1, k:k+1);
// then L(k+2:, k:k+1) = W D^{-1}. D^{-1} is formed divided by d21, which a
// 2x2 pivot makes the largest entry of D (LAPACK's dsytf2).
void SymmetricLdlt::eliminate_2x2(int k) {
  const int n = static_cast<int>(f_.rows());
  double d21 = f_(k + 1, k);
  const double d11 = f_(k + 1, k + 1) / d21, d22 = f_(k, k) / d21;
  const double t = 1.0 / (d11 * d22 - 1.0);
  d21 = t / d21;
  for (int j = k + 2; j < n; ++j) {
    const double wk = d21 * (d11 * f_(j, k) - f_(j, k + 1));
    const double wk1 = d21 * (d22 * f_(j, k + 1) - f_(j, k));
    if (wk != 0 || wk1 != 0)
      f_.col(j).segment(j, n - j) -=
          f_.col(k).segment(j, n - j) * wk + f_.col(k + 1).segment(j, n - j) * wk1;
    f_(j, k) = wk, f_(j, k + 1) = wk1;
  }
}

void SymmetricLdlt::solve_in_place(double* values) const {
  const int n = static_cast<int>(f_.rows());
  Eigen::Map<Eigen::VectorXd> b(values, n);
  // L D y = P b, one step at a time.
  int k = 0;
  for (const Step& step : steps_) {
    const int last = k + step.size - 1, rest = n - last - 1;
    std::swap(b[last], b[step.swap]);
    if (step.size == 1) {
      b.tail(rest) -= f_.col(k).tail(rest) * b[k];
      b[k] /= f_(k, k);
    } else {
      b.tail(rest) -= f_.col(k).tail(rest) * b[k] + f_.col(k + 1).tail(rest) * b[k + 1];
      const double d21 = f_(k + 1, k), d11 = f_(k, k) / d21, d22 = f_(k + 1, k + 1) / d21;
      const double denominator = d11 * d22 - 1.0, b1 = b[k] / d21, b2 = b[k + 1] / d21;
      b[k] = (d22 * b1 - b2) / denominator;
      b[k + 1] = (d11 * b2 - b1) / denominator;
    }
    k += step.size;
  }
  // L^T x = y, the steps in reverse.
  for (auto step = steps_.rbegin(); step != steps_.rend(); ++step) {
    k -= step->size;
    const int last = k + step->size - 1, rest = n - last - 1;
    for (int j = k; j <= last; ++j) b[j] -= f_.col(j).tail(rest).dot(b.tail(rest));
    std::swap(b[last], b[step->swap]);
  }
}

}  // namespace yieldtrack
