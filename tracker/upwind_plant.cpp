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
  double ratio = dt / da_;
  double inflow = birth_.dot(x_) * da_;
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    double upstream = i == 0 ? inflow : x_(i - 1);
    next_(i) = (x_(i) - ratio * (x_(i) - upstream)) * std::exp(-dt * (mortality_(i) + dilution));
  }
  x_.swap(next_);
  time_ += dt;
}

}  // namespace yieldtrack
