#include <algorithm>
#include <array>
#include <cmath>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/closed_loop.h>

namespace yieldtrack {
namespace {

using State = Eigen::Vector3d;  // theta~, z1, z2

// Dormand-Prince 5(4) tableau.
constexpr double kC[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
constexpr double kA[7][7] = {
    {0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
constexpr double kE[7] = {71.0 / 57600,      0,          -71.0 / 16695, 71.0 / 1920,
                          -17253.0 / 339200, 22.0 / 525, -1.0 / 40};

struct Sample {
  double y, y_ref, ff, e, dilution;
};

// Everything the controller sees at time t for plant output y.
Sample measure(const YieldReference& reference, const ControllerOptions& c,
               const DilutionBounds& bounds, double t, double log_y, double z2) {
  Sample s;
  s.y = std::exp(log_y);
  s.y_ref = reference.value(t);
  s.ff = feedforward(reference, t);
  s.e = log_y - std::log(s.y_ref);
  s.dilution = dilution_command(c.gains, bounds, s.ff, z2, s.e);
  return s;
}

void record(ClosedLoopResult& r, double t, const Sample& s, const Eigen::Vector2d& z,
            double theta) {
  r.t.push_back(t);
  r.y.push_back(s.y);
  r.y_ref.push_back(s.y_ref);
  r.dilution.push_back(s.dilution);
  r.z1.push_back(z(0));
  r.z2.push_back(z(1));
  r.log_error.push_back(s.e);
  r.theta.push_back(theta);
  r.feedforward.push_back(s.ff);
}

std::vector<double> output_times(const ClosedLoopOptions& o) {
  long count = static_cast<long>(std::floor(o.horizon / o.output_step + 1e-9));
  std::vector<double> times;
  for (long i = 0; i <= count; ++i) times.push_back(i * o.output_step);
  if (o.horizon - times.back() > 1e-9 * o.output_step) times.push_back(o.horizon);
  return times;
}

void check_finite(const Sample& s, double t) {
  if (!std::isfinite(s.y) || !std::isfinite(s.e) || !std::isfinite(s.dilution)) {
    throw NumericalError("closed loop: non-finite output at t = " + format_number(t));
  }
}

class FactoredLoop {
 public:
  FactoredLoop(const FactoredPlant& plant, const YieldReference& reference,
               const ControllerOptions& controller, const DilutionBounds& bounds)
      : plant_(plant), reference_(reference), controller_(controller), bounds_(bounds) {}

  Sample at(double t, const State& w) {
    ++evaluations_;
    double h = plant_.free_output(t);
    if (!(h > 0)) {
      throw NumericalError("closed loop: plant output not positive at t = " + format_number(t));
    }
    return measure(reference_, controller_, bounds_, t, std::log(h) - w(0), w(2));
  }
  State rhs(double t, const State& w) {
    Sample s = at(t, w);
    Eigen::Vector2d dz = observer_derivative(controller_.gains, w.tail<2>(), s.e, s.ff, s.dilution);
    return {s.dilution - plant_.scaling_dilution(), dz(0), dz(1)};
  }
  long evaluations() const { return evaluations_; }

 private:
  const FactoredPlant& plant_;
  const YieldReference& reference_;
  const ControllerOptions& controller_;
  DilutionBounds bounds_;
  long evaluations_ = 0;
};

// One DOPRI5 step; returns the new state and the scaled error norm.
std::pair<State, double> dopri_step(FactoredLoop& loop, double t, const State& w, double h,
                                    const State& k1, double tolerance, State& k_last) {
  std::array<State, 7> k;
  k[0] = k1;
  for (int s = 1; s < 7; ++s) {
    State stage = w;
    for (int j = 0; j < s; ++j) stage += h * kA[s][j] * k[j];
    k[s] = loop.rhs(t + kC[s] * h, stage);
  }
  State next = w;
  State error = State::Zero();
  for (int j = 0; j < 7; ++j) {
    next += h * kA[6][j] * k[j];
    error += h * kE[j] * k[j];
  }
  k_last = k[6];
  double norm = 0;
  for (int i = 0; i < 3; ++i) {
    double scale = tolerance * (1.0 + std::max(std::abs(w(i)), std::abs(next(i))));
    norm = std::max(norm, std::abs(error(i)) / scale);
  }
  return {next, norm};
}

ClosedLoopResult continuous_factored(const FactoredPlant& plant, const YieldReference& reference,
                                     const ControllerOptions& controller,
                                     const DilutionBounds& bounds,
                                     const ClosedLoopOptions& options) {
  ClosedLoopResult r;
  FactoredLoop loop(plant, reference, controller, bounds);
  double dstar = plant.scaling_dilution();
  State w(0.0, controller.observer_initial(0), controller.observer_initial(1));
  std::vector<double> times = output_times(options);
  record(r, 0.0, loop.at(0.0, w), w.tail<2>(), 0.0);
  double t = 0, h = std::min(options.output_step, 1e-3);
  State k1 = loop.rhs(t, w);
  for (std::size_t i = 1; i < times.size(); ++i) {
    while (t < times[i]) {
      double step = std::min(h, times[i] - t);
      bool lands = step >= times[i] - t;
      State k_last;
      auto [next, err] = dopri_step(loop, t, w, step, k1, options.tolerance, k_last);
      if (!next.allFinite()) throw NumericalError("closed loop: non-finite state");
      double factor = err > 0 ? 0.9 * std::pow(err, -0.2) : 5.0;
      if (err <= 1.0) {
        t = lands ? times[i] : t + step;
        w = next;
        k1 = k_last;
        ++r.steps;
        h = step * std::clamp(factor, 0.2, 5.0);
      } else {
        ++r.rejected_steps;
        h = step * std::clamp(factor, 0.1, 0.9);
        if (h < 1e-14 * (1 + t)) throw NumericalError("closed loop: step size underflow");
      }
    }
    Sample s = loop.at(t, w);
    check_finite(s, t);
    record(r, t, s, w.tail<2>(), w(0) + dstar * t);
  }
  r.output_evaluations = loop.evaluations();
  return r;
}

ClosedLoopResult sampled_factored(const FactoredPlant& plant, const YieldReference& reference,
                                  const ControllerOptions& controller, const DilutionBounds& bounds,
                                  const ClosedLoopOptions& options) {
  ClosedLoopResult r;
  double period = controller.sample_period, dstar = plant.scaling_dilution();
  DiscreteObserver observer = discretise_observer(controller.gains, period);
  std::vector<double> times = output_times(options);
  Eigen::Vector2d z = controller.observer_initial;
  double theta_k = 0, t_k = 0;  // theta~ at the current sample
  auto log_y = [&](double t, double theta) { return std::log(plant.free_output(t)) - theta; };
  Sample held = measure(reference, controller, bounds, 0.0, log_y(0.0, 0.0), z(1));
  std::size_t i = 0;
  long k = 0;
  while (i < times.size()) {
    double t_next = (k + 1) * period;
    while (i < times.size() && times[i] < t_next - 1e-12 * period) {
      double theta = theta_k + (held.dilution - dstar) * (times[i] - t_k);
      Sample s = measure(reference, controller, bounds, times[i], log_y(times[i], theta), z(1));
      s.dilution = held.dilution;  // the held command, not a new one
      check_finite(s, times[i]);
      record(r, times[i], s, z, theta + dstar * times[i]);
      ++i;
    }
    theta_k += (held.dilution - dstar) * (t_next - t_k);
    z = observer.step(controller.gains, z, held.e, held.ff, held.dilution);
    t_k = t_next;
    ++k;
    ++r.steps;
    held = measure(reference, controller, bounds, t_k, log_y(t_k, theta_k), z(1));
  }
  return r;
}

}  // namespace

void validate_closed_loop(const ClosedLoopOptions& o) {
  if (!(o.horizon > 0) || !std::isfinite(o.horizon)) {
    throw InputError("simulation.horizon", format_number(o.horizon), "must be positive");
  }
  if (!(o.output_step > 0) || !std::isfinite(o.output_step)) {
    throw InputError("simulation.output_step", format_number(o.output_step), "must be positive");
  }
  if (o.output_step > o.horizon) {
    throw InputError("simulation.output_step", format_number(o.output_step),
                     "must not exceed the horizon " + format_number(o.horizon));
  }
  if (!(o.tolerance > 0) || o.tolerance >= 1e-2) {
    throw InputError("simulation.tolerance", format_number(o.tolerance), "must be in (0, 0.01)");
  }
}

ClosedLoopResult simulate_closed_loop(const FactoredPlant& plant, const YieldReference& reference,
                                      const ControllerOptions& controller,
                                      const DilutionBounds& bounds,
                                      const ClosedLoopOptions& options) {
  validate_closed_loop(options);
  validate_controller(controller);
  if (plant.horizon() < options.horizon * (1 - 1e-12)) {
    throw NumericalError("closed loop: plant prepared for a shorter horizon");
  }
  ClosedLoopResult r = controller.sample_period > 0
                           ? sampled_factored(plant, reference, controller, bounds, options)
                           : continuous_factored(plant, reference, controller, bounds, options);
  r.plant = plant.name();
  r.plant_dilution = plant.scaling_dilution();
  return r;
}

ClosedLoopResult simulate_closed_loop(UpwindPlant& plant, const YieldReference& reference,
                                      const ControllerOptions& controller,
                                      const DilutionBounds& bounds,
                                      const ClosedLoopOptions& options) {
  validate_closed_loop(options);
  validate_controller(controller);
  ClosedLoopResult r;
  r.plant = "upwind";
  long substeps = static_cast<long>(std::ceil(options.output_step / plant.max_time_step() - 1e-9));
  double dt = options.output_step / substeps, period = controller.sample_period;
  bool sampled = period > 0;
  DiscreteObserver per_step = discretise_observer(controller.gains, dt);
  DiscreteObserver per_sample = discretise_observer(controller.gains, sampled ? period : dt);
  std::vector<double> times = output_times(options);
  Eigen::Vector2d z = controller.observer_initial;
  double t = 0, theta = 0, next_sample = 0, eps = 1e-9 * dt;
  Sample held{};
  std::size_t i = 0;
  while (true) {
    Sample s = measure(reference, controller, bounds, t, std::log(plant.output()), z(1));
    if (sampled && t >= next_sample - eps) {
      if (t > 0) {
        z = per_sample.step(controller.gains, z, held.e, held.ff, held.dilution);
        s = measure(reference, controller, bounds, t, std::log(plant.output()), z(1));
      }
      held = s;
      next_sample += period;
    }
    if (sampled) s.dilution = held.dilution;
    check_finite(s, t);
    if (t >= times[i] - eps) {
      record(r, times[i], s, z, theta);
      if (++i == times.size()) break;
    }
    double h = std::min(dt, times[i] - t);
    if (!sampled) {
      z = h >= dt - eps ? per_step.step(controller.gains, z, s.e, s.ff, s.dilution)
                        : discretise_observer(controller.gains, h)
                              .step(controller.gains, z, s.e, s.ff, s.dilution);
    }
    plant.step(h, s.dilution);
    theta += h * s.dilution;
    t = std::abs(t + h - times[i]) <= eps ? times[i] : t + h;
    ++r.steps;
  }
  return r;
}

}  // namespace yieldtrack
