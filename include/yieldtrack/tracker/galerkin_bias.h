// The steady state the Galerkin plant converges to, against the exact one.
//
// Held at D = D*, the exact free output scaled by e^{-D* t} tends to
//   Pi(x0) <p, x*> = Pi(x0)                       (def_Pi), (x*(a)),
// whatever the plant; the Galerkin system (lambda_dot) tends to the amplitude
// of its eigenvalue-D* mode: lambda0 = sum_i c_i v_i over the eigenvectors of
// M^{-1}N, limit = c_* p^T v_* with v_* the eigenvector of the eigenvalue
// nearest D*. With the paper's basis (phi1 = x0) the two differ on general
// models (2.3 % with 2 pairs on A = 3, mu = 0.2 + 0.3a, k = 4a^2 e^{-a},
// p = 0.5 + a^2/3), with no other sign: the bias is a design error, so it is
// reported when it exceeds kGalerkinBiasLimit.
// Thread-safety: a plain function of its (const) arguments.
#pragma once

#include <optional>
#include <string>

#include <yieldtrack/tracker/galerkin_plant.h>

namespace yieldtrack {

constexpr double kGalerkinBiasLimit = 1e-3;

struct GalerkinBias {
  double galerkin_limit = 0;  // c_* p^T v_*
  double exact_limit = 0;     // Pi(x0)
  double relative = 0;        // |galerkin_limit / exact_limit - 1|
};

// `exact_projection` is Pi(x0) on the plant's equilibrium (Equilibrium::projection).
GalerkinBias galerkin_bias(const GalerkinPlant& plant, double exact_projection);

// The warning for a bias above kGalerkinBiasLimit, or nothing.
std::optional<std::string> galerkin_bias_warning(const GalerkinPlant& plant,
                                                 double exact_projection);

}  // namespace yieldtrack
