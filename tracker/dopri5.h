// Dormand-Prince 5(4) step with its free 4th-order dense output (Hairer,
// Norsett & Wanner, Solving ODE I, II.6): one step of size h from (t, w)
// returns the 5th-order solution, the embedded error estimate and the five
// coefficient vectors of the interpolant
//   w(t + s h) = c0 + s (c1 + (1 - s) (c2 + s (c3 + (1 - s) c4))),  s in [0, 1],
// which uses only the seven stages of the step (no extra evaluation).
// Private to tracker/. Stateless, thread-safe.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace yieldtrack::dopri5 {

inline constexpr double kC[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
inline constexpr double kA[7][6] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
inline constexpr double kB[7] = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784,
                                 11.0 / 84,  0};
inline constexpr double kE[7] = {71.0 / 57600,      0,          -71.0 / 16695, 71.0 / 1920,
                                 -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
inline constexpr double kD[7] = {-12715105075.0 / 11282082432.0,  0,
                                 87487479700.0 / 32700410799.0,   -10690763975.0 / 1880347072.0,
                                 701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0,
                                 69997945.0 / 29380423.0};

template <class State>
struct Step {
  State next;                  // 5th-order solution at t + h
  State k_last;                // f(t + h, next) (first stage of the next step)
  double error_norm = 0;       // max_i |err_i| / (tol (1 + max(|w_i|, |next_i|)))
  std::array<State, 5> dense;  // interpolant coefficients c0..c4
};

template <class State, class Rhs>
Step<State> step(Rhs&& rhs, double t, const State& w, double h, const State& k1, double tolerance) {
  std::array<State, 7> k;
  k[0] = k1;
  for (int s = 1; s < 7; ++s) {
    State stage = w;
    for (int j = 0; j < s; ++j) stage += h * kA[s][j] * k[j];
    k[s] = rhs(t + kC[s] * h, stage);
  }
  Step<State> out;
  out.next = w;
  State error = State::Zero(), dense4 = State::Zero();
  for (int j = 0; j < 7; ++j) {
    out.next += h * kB[j] * k[j];
    error += h * kE[j] * k[j];
    dense4 += h * kD[j] * k[j];
  }
  out.k_last = k[6];
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    double scale = tolerance * (1.0 + std::max(std::abs(w(i)), std::abs(out.next(i))));
    out.error_norm = std::max(out.error_norm, std::abs(error(i)) / scale);
  }
  State c1 = out.next - w, c2 = h * k[0] - c1;
  out.dense = {w, c1, c2, c1 - h * k[6] - c2, dense4};
  return out;
}

template <class T>
T interpolate(const std::array<T, 5>& c, double s) {
  double r = 1.0 - s;
  return c[0] + s * (c[1] + r * (c[2] + s * (c[3] + r * c[4])));
}

}  // namespace yieldtrack::dopri5
