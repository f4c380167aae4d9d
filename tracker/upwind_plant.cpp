#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/upwind_plant.h>

namespace yieldtrack {

UpwindPlant::UpwindPlant(const AgeModel& model, const AgeFunction& x0,
                         const UpwindOptions& options) {
  if (options.cells < 2) {
    throw InputError("simulation.cells", std::to_string(options.cells), "must be >= 2");
  }
  if (!(options.cfl > 0 && options.cfl <= 1)) {
    throw InputError("simulation.cfl", format_number(options.cfl), "must be in (0, 1]");
  }
  int n = options.cells;
  da_ = model.age_max / n;
  cfl_ = options.cfl;
  ages_.resize(n);
  x_.resize(n);
  mortality_.resize(n);
  birth_.resize(n);
  weight_.resize(n);
  for (int i = 0; i < n; ++i) {
    double a = (i + 0.5) * da_;
    ages_(i) = a;
    x_(i) = x0(a);
    mortality_(i) = model.mortality(a);
    birth_(i) = model.birth_kernel(a);
    weight_(i) = model.output_weight(a);
  }
  next_.resize(n);
}

double UpwindPlant::output() const { return weight_.dot(x_) * da_; }

void UpwindPlant::step(double dt, double dilution) {
  if (dt > max_time_step() * (1 + 1e-12)) {
    throw NumericalError("upwind plant: time step above the CFL limit");
  }
  if (dt != decay_step_) {  // exp(-dt mu_i), recomputed only when dt changes
    decay_ = (-dt * mortality_.array()).exp().matrix();
    decay_step_ = dt;
  }
  const double ratio = dt / da_, keep = 1.0 - ratio, common = std::exp(-dt * dilution);
  const double inflow = birth_.dot(x_) * da_;
  const Eigen::Index n = x_.size();
  // exp(-dt (mu_i + D)) = exp(-dt mu_i) exp(-dt D): one exp per step, not per cell.
  next_(0) = (keep * x_(0) + ratio * inflow) * decay_(0) * common;
  next_.tail(n - 1).array() = (keep * x_.tail(n - 1).array() + ratio * x_.head(n - 1).array()) *
                              decay_.tail(n - 1).array() * common;
  x_.swap(next_);
  time_ += dt;
}

}  // namespace yieldtrack
