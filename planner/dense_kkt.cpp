// dmumps_c for the Ipopt module: small KKT systems dense, the others to MUMPS
// (planner/dense_kkt.h states the method).
//
// The calls Ipopt makes (IpMumpsSolverInterface.cpp) are JOB = -1 (initialise),
// 1 (analyse the pattern irn/jcn, 1-based triplets of one triangle, repeated
// positions summed), 2 (factorise the values a; INFO(1) = -10 when singular,
// INFOG(12) the number of negative pivots), 3 (solve for rhs in place) and -2
// (free). An instance starts without MUMPS: MUMPS is initialised only when the
// instance needs it, and then sees the controls the caller has set since, as
// if it had been initialised first (controls the caller never set keep MUMPS's
// defaults).
#include "planner/dense_kkt.h"

#include <dmumps_c.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "planner/symmetric_ldlt.h"

extern "C" {
void __real_dmumps_c(DMUMPS_STRUC_C* id);
void __wrap_dmumps_c(DMUMPS_STRUC_C* id);
}

namespace yieldtrack {

namespace {

thread_local int dense_limit = 0;
thread_local KktFactorisationCounts counted;

constexpr MUMPS_INT kUnset = std::numeric_limits<MUMPS_INT>::min();
constexpr int kSingular = -10;  // MUMPS's INFO(1) for a numerically singular matrix

bool factorises(MUMPS_INT job) { return job == 2 || job == 4 || job == 5 || job == 6; }

void set_status(DMUMPS_STRUC_C* id, MUMPS_INT status) { id->info[0] = id->infog[0] = status; }

// One MUMPS instance of the caller's (one DMUMPS_STRUC_C), used by one thread.
class Instance {
 public:
  // JOB = -1 without MUMPS.
  Instance(DMUMPS_STRUC_C* id, int limit) : limit_(limit) {
    std::fill(std::begin(id->icntl), std::end(id->icntl), kUnset);
    std::fill(std::begin(id->cntl), std::end(id->cntl), std::numeric_limits<double>::quiet_NaN());
    std::fill(std::begin(id->info), std::end(id->info), 0);
    std::fill(std::begin(id->infog), std::end(id->infog), 0);
    id->irn = id->jcn = nullptr, id->a = id->rhs = nullptr;
    id->nnz = 0, id->nrhs = 1, id->lrhs = 0;
  }

  void call(DMUMPS_STRUC_C* id) {
    if (!mumps_) {
      if (id->job == 1 && analyse(id)) return;
      if (id->job == 2 && (id->icntl[23] == kUnset || id->icntl[23] == 0) && analysed_) {
        factorise(id);
        return;
      }
      if (id->job == 3 && factorised_) {
        solve(id);
        return;
      }
      if (id->job == -2) return;  // MUMPS never initialised: nothing to free
      hand_to_mumps(id);
    }
    if (factorises(id->job)) ++counted.mumps;
    __real_dmumps_c(id);
  }

 private:
  // MUMPS initialised now, with the caller's fields and controls restored, and
  // the pattern analysed again if this instance had analysed it.
  void hand_to_mumps(DMUMPS_STRUC_C* id) {
    const DMUMPS_STRUC_C caller = *id;
    id->job = -1;
    __real_dmumps_c(id);
    id->n = caller.n, id->nz = caller.nz, id->nnz = caller.nnz;
    id->irn = caller.irn, id->jcn = caller.jcn, id->a = caller.a, id->rhs = caller.rhs;
    id->nrhs = caller.nrhs, id->lrhs = caller.lrhs;
    for (std::size_t k = 0; k < std::size(id->icntl); ++k)
      if (caller.icntl[k] != kUnset) id->icntl[k] = caller.icntl[k];
    for (std::size_t k = 0; k < std::size(id->cntl); ++k)
      if (!std::isnan(caller.cntl[k])) id->cntl[k] = caller.cntl[k];
    mumps_ = true;
    if (analysed_ && caller.job != 1) {
      id->job = 1;
      __real_dmumps_c(id);
    }
    id->job = caller.job;
  }

  // JOB = 1: accepted when the system is small enough and its pattern valid.
  bool analyse(DMUMPS_STRUC_C* id) {
    const long long entries = id->nnz > 0 ? static_cast<long long>(id->nnz) : id->nz;
    if (id->n <= 0 || id->n > limit_ || entries < 0 || (entries > 0 && (!id->irn || !id->jcn)))
      return false;
    for (long long k = 0; k < entries; ++k)
      if (id->irn[k] < 1 || id->irn[k] > id->n || id->jcn[k] < 1 || id->jcn[k] > id->n)
        return false;
    n_ = id->n, entries_ = entries;
    analysed_ = true, factorised_ = false;
    set_status(id, 0);
    id->infog[6] = 0, id->infog[22] = 0;  // no ordering, no permutation
    return true;
  }

  // JOB = 2: S K S = P L D L^T P^T and the inertia of D.
  void factorise(DMUMPS_STRUC_C* id) {
    ++counted.dense;
    factorised_ = false;
    matrix_.setZero(n_, n_);  // lower triangle
    for (long long k = 0; k < entries_; ++k) {
      const int i = id->irn[k] - 1, j = id->jcn[k] - 1;
      matrix_(std::max(i, j), std::min(i, j)) += id->a[k];
    }
    equilibrate();
    if (!ldlt_.factorise(std::move(matrix_))) {
      set_status(id, kSingular);
      return;
    }
    set_status(id, 0);
    id->info[11] = id->infog[11] = ldlt_.negative_eigenvalues();
    factorised_ = true;
  }

  // Ruiz's equilibration with powers of two: every row of S K S has its
  // largest entry in [1/2, 4) (rows of zeros excepted), in a few sweeps over
  // the nonzero entries.
  void equilibrate() {
    const Eigen::Index n = n_;
    rows_.clear(), columns_.clear(), sizes_.clear();
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = j; i < n; ++i)
        if (matrix_(i, j) != 0)
          rows_.push_back(i), columns_.push_back(j), sizes_.push_back(std::abs(matrix_(i, j)));
    scale_.setOnes(n);
    Eigen::VectorXd factor(n);
    for (int sweep = 0; sweep < 20; ++sweep) {
      factor.setZero();  // the rows' largest entries first
      for (std::size_t k = 0; k < sizes_.size(); ++k) {
        const double size = sizes_[k] * scale_[rows_[k]] * scale_[columns_[k]];
        factor[rows_[k]] = std::max(factor[rows_[k]], size);
        factor[columns_[k]] = std::max(factor[columns_[k]], size);
      }
      bool balanced = true;
      for (Eigen::Index i = 0; i < n; ++i) {
        int exponent = 0;
        std::frexp(factor[i], &exponent);  // largest = m 2^exponent, m in [1/2, 1)
        const int shift = factor[i] > 0 ? (exponent - 1) / 2 : 0;
        scale_[i] = std::ldexp(scale_[i], -shift);
        balanced = balanced && shift == 0;
      }
      if (balanced) break;
    }
    for (std::size_t k = 0; k < sizes_.size(); ++k)
      matrix_(rows_[k], columns_[k]) *= scale_[rows_[k]] * scale_[columns_[k]];
  }

  // JOB = 3: x = S (S K S)^{-1} S b for each right-hand side, in place.
  void solve(DMUMPS_STRUC_C* id) const {
    const int count = std::max<MUMPS_INT>(id->nrhs, 1), stride = std::max(id->lrhs, n_);
    for (int r = 0; r < count; ++r) {
      Eigen::Map<Eigen::VectorXd> b(id->rhs + static_cast<std::ptrdiff_t>(r) * stride, n_);
      b.array() *= scale_.array();
      ldlt_.solve_in_place(b.data());
      b.array() *= scale_.array();
    }
    set_status(id, 0);
  }

  int limit_;
  bool mumps_ = false, analysed_ = false, factorised_ = false;
  int n_ = 0;
  long long entries_ = 0;
  Eigen::MatrixXd matrix_;
  Eigen::VectorXd scale_;
  std::vector<Eigen::Index> rows_, columns_;  // the nonzeros of the lower triangle
  std::vector<double> sizes_;                 // and their magnitudes
  SymmetricLdlt ldlt_;
};

class Instances {
 public:
  void open(DMUMPS_STRUC_C* id, int limit) {
    const std::lock_guard<std::mutex> locked(lock_);
    instances_[id] = std::make_unique<Instance>(id, limit);
  }
  Instance* find(const DMUMPS_STRUC_C* id) {
    const std::lock_guard<std::mutex> locked(lock_);
    auto it = instances_.find(id);
    return it == instances_.end() ? nullptr : it->second.get();
  }
  void close(const DMUMPS_STRUC_C* id) {
    const std::lock_guard<std::mutex> locked(lock_);
    instances_.erase(id);
  }

 private:
  std::mutex lock_;
  std::map<const DMUMPS_STRUC_C*, std::unique_ptr<Instance>> instances_;
};

Instances& instances() {
  static Instances all;
  return all;
}

}  // namespace

DenseKktScope::DenseKktScope(int limit) : previous_limit_(dense_limit) {
  dense_limit = limit;
  counted = {};
}

DenseKktScope::~DenseKktScope() { dense_limit = previous_limit_; }

KktFactorisationCounts DenseKktScope::counts() const { return counted; }

}  // namespace yieldtrack

extern "C" void __wrap_dmumps_c(DMUMPS_STRUC_C* id) {
  using yieldtrack::instances;
  if (id->job == -1 && yieldtrack::dense_limit > 0) {
    instances().open(id, yieldtrack::dense_limit);
    return;
  }
  yieldtrack::Instance* instance = instances().find(id);
  if (instance == nullptr) {  // an instance MUMPS holds from the start
    if (yieldtrack::factorises(id->job)) ++yieldtrack::counted.mumps;
    __real_dmumps_c(id);
    return;
  }
  instance->call(id);
  if (id->job == -2) instances().close(id);
}
