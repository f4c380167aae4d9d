#include "planner/plan_integrands.h"

#include <cmath>

namespace yieldtrack {

Integrand yield_integrand(double v, double /*v1*/, double weight) {
  const double phi = -weight * std::exp(v);
  Integrand r;
  r.value = r.dv = r.dvv = phi;
  return r;
}

Integrand harvest_integrand(double v, double v1, double weight, double dilution) {
  const double e = weight * std::exp(v);
  Integrand r;
  r.value = r.dv = r.dvv = -(dilution - v1) * e;
  r.dv1 = r.dvv1 = e;
  return r;
}

Integrand demand_integrand(double v, double v1, double demand, double dilution) {
  const double e = std::exp(v);
  const double h = (dilution - v1) * e;  // H, with H_v = H, H_v' = -e^v, H_vv' = -e^v
  const double residual = h - demand;
  Integrand r;
  r.value = residual * residual;
  r.dv = 2 * residual * h;
  r.dv1 = -2 * residual * e;
  r.dvv = 2 * (h * h + residual * h);
  r.dvv1 = 2 * (-h * e - residual * e);
  r.dv1v1 = 2 * e * e;
  return r;
}

}  // namespace yieldtrack
