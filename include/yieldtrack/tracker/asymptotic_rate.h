// The sharp asymptotic rate of the tracking error (docs/certificate.md).
//
// While D is not saturated, e = ln(y/y_ref), z1 and w = z2 - D* obey exactly
// (the input factors out, no linearisation):
//   d/dt [e, z1, w] = M [e, z1, w] + [(ln h~)', 0, 0],                (error_loop)
//   M = [[-gamma, 0, -1], [l1 - gamma, -l1, 0], [l2, -l2, 0]],
//   det(sI - M) = (s + gamma)(s^2 + l1 s + l2),
// with h~ = e^{-D* t} h the plant's scaled free output, whose log-derivative
// decays like e^{Re s1 t} (s1 the dominant non-zero root of the characteristic
// equation, model/spectrum.h). Hence, once D stays unsaturated, e decays at
//   r = min(|Re s1|, -alpha(M))    (alpha = the largest real part of eig M).
// Sampled data (period T, zero-order hold, the observer discretised exactly):
// over one period [e, z1, w]_{k+1} = Md [e, z1, w]_k + forcing, and the
// controller's rate is -ln rho(Md) / T.
// Pole placement: gains (gamma, l1, l2) = (r, 2r, 2r^2) put eig M at
// {-r, -r +- j r}, so -alpha(M) = r exactly (the paper's (2, 4, 8) is r = 2).
// Plain functions and value types: thread-safe.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>

#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/controller.h>

namespace yieldtrack {

struct AsymptoticRate {
  double value = 0;                    // r = min(spectral_gap, controller_rate)
  std::string limited_by;              // "population" | "controller"
  std::optional<double> spectral_gap;  // |Re s1|; none when no non-zero root was found
  double controller_rate = 0;          // -alpha(M), or -ln rho(Md) / T for sampled data
  double sample_period = 0;            // 0: continuous time
  bool stable = false;                 // controller_rate > 0
  std::string note;                    // what the value assumes
};

Eigen::Matrix3d error_loop_matrix(const ControllerGains& gains);  // M of (error_loop)
// Md: the sampled loop over one period T > 0 (D and the observer input held).
Eigen::Matrix3d sampled_error_loop_matrix(const ControllerGains& gains, double period);
// -alpha(M) (period 0) or -ln rho(Md) / T, from the eigenvalues of the matrix.
double controller_rate(const ControllerGains& gains, double sample_period = 0);
// |Re s1| of the dominant non-zero root; none if the spectrum lists no such root.
std::optional<double> spectral_gap(const Spectrum& spectrum);

AsymptoticRate asymptotic_rate(const Spectrum& spectrum, const ControllerGains& gains,
                               double sample_period = 0);

// Gains with -alpha(M) = rate (continuous time). InputError (field `field`)
// unless 0 < rate < spectral_gap: the population's own modes cannot be beaten.
// One line: "sharp rate r = 2 (limited by the controller: -alpha(M) = 2, |Re s1| = 2.017)".
std::string asymptotic_rate_summary(const AsymptoticRate& rate);

ControllerGains place_gains(double rate, std::optional<double> spectral_gap,
                            const std::string& field = "--rate");

}  // namespace yieldtrack
