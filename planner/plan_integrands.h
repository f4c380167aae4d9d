// Pointwise integrands phi(v, v') of the planning objectives, with the partial
// derivatives the exact gradient and Hessian need (chain rule through the
// B-spline: v = B p, v' = B1 p at the quadrature nodes, see plan_problem.h).
// In the tracked regime D_ref = D* - v' and the harvest rate is
// H = (D* - v') e^v (docs/planner.md). Objectives are minimised, so the
// rewards carry a minus sign.
#pragma once

namespace yieldtrack {

struct Integrand {
  double value = 0;
  double dv = 0, dv1 = 0;               // d/dv, d/dv'
  double dvv = 0, dvv1 = 0, dv1v1 = 0;  // second partial derivatives
};

// yield:    phi = -w e^v
Integrand yield_integrand(double v, double v1, double weight);
// harvest:  phi = -w (D* - v') e^v
Integrand harvest_integrand(double v, double v1, double weight, double dilution);
// demand:   phi = (H - d)^2,  H = (D* - v') e^v
Integrand demand_integrand(double v, double v1, double demand, double dilution);

}  // namespace yieldtrack
