// The paper's 2-DOF output-feedback controller (D_FF)-(D_CL):
//   D_FF = -y_ref'/y_ref                                   (D_FF)
//   D    = sat(D_FF + z2 + gamma e),  e = ln(y/y_ref)        (D_FB), (D_CL)
//   z'   = L z + [l1 e + D_FF - D, l2 e],  L = [[-l1, 1], [-l2, 0]]   (z_dot)
// z2 estimates D*. The law uses no model parameter, only the dilution
// bounds [D_min, D_max] and the gains gamma, l1, l2 > 0.
// Sampled data (sample_period > 0): e and D_FF are measured at t_k = kT, D is
// held over [t_k, t_k + T) (zero-order hold), and the observer is the exact
// discretisation of (z_dot) with its input held: z_{k+1} = Phi z_k + Gamma u_k.
// Open loop (open_loop set, tracker/open_loop.h): D = clip(D_ol(t)) replaces
// (D_CL); the observer still runs, driven by the applied D.
//
// Thread safety: plain values and pure functions; safe to use from any thread.
#pragma once

#include <Eigen/Dense>
#include <optional>

#include <yieldtrack/model/reference.h>
#include <yieldtrack/tracker/open_loop.h>

namespace yieldtrack {

struct ControllerGains {
  double gamma = 2.0;
  double l1 = 4.0, l2 = 8.0;
};

struct ControllerOptions {
  ControllerGains gains;
  Eigen::Vector2d observer_initial{0.0, 0.5};  // z0; z0[1] is the initial guess of D*
  double sample_period = 0.0;                  // 0 = continuous time
  std::optional<OpenLoopOptions> open_loop;    // empty: the feedback law (D_CL)

  bool is_open_loop() const { return open_loop.has_value(); }
};

struct DilutionBounds {
  double min = 0, max = 0;
};

// InputError (fields "controller.gamma", ...) for gains <= 0 or a negative period.
void validate_controller(const ControllerOptions& options);

double feedforward(const YieldReference& reference, double t);  // D_FF(t)
double dilution_command(const ControllerGains& gains, const DilutionBounds& bounds,
                        double feedforward, double z2, double log_error);  // (D_CL)
Eigen::Vector2d observer_derivative(const ControllerGains& gains, const Eigen::Vector2d& z,
                                    double log_error, double feedforward,
                                    double dilution);  // (z_dot)

// Exact ZOH discretisation of (z_dot) over one period T.
struct DiscreteObserver {
  Eigen::Matrix2d phi;    // e^{L T}
  Eigen::Matrix2d gamma;  // int_0^T e^{L s} ds
  Eigen::Vector2d step(const ControllerGains& gains, const Eigen::Vector2d& z, double log_error,
                       double feedforward, double dilution) const;
};
DiscreteObserver discretise_observer(const ControllerGains& gains, double period);

}  // namespace yieldtrack
