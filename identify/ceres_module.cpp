// Entry points of the module libyieldtrack_ceres.so (identify/least_squares.cpp
// linked with Ceres Solver and its libraries: glog, gflags, SuiteSparse, BLAS,
// LAPACK); identify/least_squares_loader.cpp opens it at the first fit, so that
// the other commands start without them (model/module_loader.h). No exception
// leaves the module: a failure comes back in `error`.
#include <exception>
#include <string>

#include "identify/least_squares.h"

namespace {

template <class F>
void guarded(std::string* error, F&& f) {
  try {
    f();
  } catch (const std::exception& failure) {
    *error = failure.what();
  } catch (...) {
    *error = "Ceres module: unknown exception";
  }
}

}  // namespace

using namespace yieldtrack::identify_detail;

extern "C" __attribute__((visibility("default"))) void yieldtrack_ceres_minimise(
    const LeastSquaresProblem* problem, const Eigen::VectorXd* start, const std::vector<bool>* free,
    LeastSquaresResult* result, std::string* error) {
  guarded(error, [&] { *result = ceres_minimise(*problem, *start, *free); });
}

extern "C" __attribute__((visibility("default"))) void yieldtrack_ceres_covariance(
    const LeastSquaresProblem* problem, const Eigen::VectorXd* theta, JacobianCovariance* result,
    std::string* error) {
  guarded(error, [&] { *result = ceres_covariance(*problem, *theta); });
}
