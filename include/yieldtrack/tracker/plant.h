// Plants whose input factors out (Proposition 1 of the paper).
//
// Because D(t) acts on every age alike, x(a,t) = exp(-int_0^t D) u(a,t), where
// u solves (PDE)-(BC) with D = 0 from x0. A plant of this kind is therefore
// fully described by one input-independent function, the scaled free output
//   h(t) = e^{-D* t} <p, u[t]>,
// and for ANY input D the output is
//   y(t) = exp(-int_0^t (D(s) - D*) ds) h(t).
// The closed loop is then a 3-state ODE (theta = int (D - D*), z1, z2)
// driven by h (tracker/closed_loop.h). D* here is the plant model's own
// equilibrium dilution; it only scales, the controller never sees it.
//
// Implementations: CharacteristicsPlant (exact, renewal equation; the paper's
// "Delay model") and GalerkinPlant (the paper's section 6).
//
// Thread safety: implementations are immutable after construction and their const members may be
// called from many threads at once; both plants of the library are.
#pragma once

#include <string>

namespace yieldtrack {

class FactoredPlant {
 public:
  virtual ~FactoredPlant();
  virtual std::string name() const = 0;  // "characteristics", "galerkin"
  // D* of the simulated model, the exponent of the scaling e^{-D* t}.
  virtual double scaling_dilution() const = 0;
  // h(t) for 0 <= t <= horizon(); accurate at any t in that range.
  virtual double free_output(double t) const = 0;
  virtual double horizon() const = 0;
};

}  // namespace yieldtrack
