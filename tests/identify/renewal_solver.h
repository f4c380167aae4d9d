// An independent solver of the D = 0 chemostat for the identification tests
// (not the library's plant): births B(t) = x(0, t) from the renewal equation
//   B(t) = int_0^{min(t, A)} k(a) S(a) B(t - a) da + F(t),
//   F(t) = int_t^A k(a) x0(a - t) S(a) / S(a - t) da,     S(a) = exp(-int_0^a mu),
// by the trapezoidal rule on the grid t_n = n h (h = A / N), and the output
//   <p, u[t]> = int_0^{min(t, A)} p(a) S(a) B(t - a) da + int_t^A p(a) x0(a - t) S(a) / S(a - t)
//   da,
// the second integrals by composite Gauss-Legendre (smooth in a). The error is
// O(h^2) with an expansion in h^2 (grid-aligned kinks at t = j A), removed by
// Richardson extrapolation from N and 2N: O(h^4). Any x0, compatible with
// (BC) or not (the jump along a = t is between the two integrals).
#pragma once

#include <cmath>
#include <functional>
#include <vector>

namespace yieldtrack::testing {

struct RenewalModel {
  double age_max = 2;
  std::function<double(double)> mortality_integral;  // int_0^a mu
  std::function<double(double)> kernel, output_weight, initial_profile;
};

namespace renewal_detail {

// Nodes and weights of 20-point Gauss-Legendre on [-1, 1] (Newton on P_20).
inline void gauss_legendre(std::vector<double>& x, std::vector<double>& w) {
  const int n = 20;
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * dp * dp);
  }
}

// int_t^A f(a) x0(a - t) S(a) / S(a - t) da on 8 panels.
inline double old_cells(const RenewalModel& m, const std::function<double(double)>& f, double t) {
  if (t >= m.age_max) return 0;
  static thread_local std::vector<double> x, w;
  if (x.empty()) gauss_legendre(x, w);
  double sum = 0;
  const int panels = 8;
  for (int q = 0; q < panels; ++q) {
    const double lo = t + (m.age_max - t) * q / panels, hi = t + (m.age_max - t) * (q + 1) / panels;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double a = 0.5 * (hi - lo) * x[i] + 0.5 * (hi + lo);
      sum += 0.5 * (hi - lo) * w[i] * f(a) * m.initial_profile(a - t) *
             std::exp(-(m.mortality_integral(a) - m.mortality_integral(a - t)));
    }
  }
  return sum;
}

// <p, u[t_n]> for n = 0 .. horizon / h on h = A / N.
inline std::vector<double> trapezoid(const RenewalModel& m, double horizon, int steps_per_age) {
  const int N = steps_per_age;
  const double h = m.age_max / N;
  const int nt = static_cast<int>(std::lround(horizon / h));
  std::vector<double> K(N + 1), P(N + 1), B(nt + 1), y(nt + 1);
  for (int j = 0; j <= N; ++j) {
    const double a = j * h, s = std::exp(-m.mortality_integral(a));
    K[j] = m.kernel(a) * s;
    P[j] = m.output_weight(a) * s;
  }
  for (int n = 0; n <= nt; ++n) {
    const double t = n * h;
    const int top = std::min(n, N);
    double births = 0, output = 0;
    for (int j = 1; j <= top; ++j) {
      const double weight = j == top ? 0.5 : 1.0;
      births += weight * K[j] * B[n - j];
      output += weight * P[j] * B[n - j];
    }
    if (top == 0) {
      B[n] = old_cells(m, m.kernel, t);
      y[n] = old_cells(m, m.output_weight, t);
      continue;
    }
    B[n] = (h * births + old_cells(m, m.kernel, t)) / (1 - 0.5 * h * K[0]);
    y[n] = h * (output + 0.5 * P[0] * B[n]) + old_cells(m, m.output_weight, t);
  }
  return y;
}

}  // namespace renewal_detail

// <p, u[t]> at t = n A / steps_per_age, n = 0 .. horizon N / A, extrapolated
// from the trapezoidal solutions with N and 2N steps per age.
inline std::vector<double> renewal_free_output(const RenewalModel& m, double horizon,
                                               int steps_per_age) {
  const std::vector<double> coarse = renewal_detail::trapezoid(m, horizon, steps_per_age);
  const std::vector<double> fine = renewal_detail::trapezoid(m, horizon, 2 * steps_per_age);
  std::vector<double> y(coarse.size());
  for (std::size_t n = 0; n < y.size(); ++n) y[n] = (4 * fine[2 * n] - coarse[n]) / 3;
  return y;
}

}  // namespace yieldtrack::testing
