#include <algorithm>
#include <cmath>
#include <limits>

#include "tracker/dopri5.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/closed_loop.h>

namespace yieldtrack {
namespace {

// theta~, z1, z2, int D y, then applied D (with an actuator), int w D y, int (D y - d)^2
// and one unused entry (always 0) so that the vector operations run in pairs. A loop
// without actuator, price or demand integrates the first four only (half the work per stage).
enum : int { kTheta, kZ1, kZ2, kHarvest, kPump, kRevenue, kMisfit };
template <int N>
using StateOf = Eigen::Matrix<double, N, 1>;
constexpr int kShort = 4, kLong = 8;
using State = StateOf<kLong>;

struct Sample {
  double y, y_ref, ff, e, measured, command, dilution;  // e: truth, measured: e_m
};

// The controller's input held over one sampling period.
struct Held {
  double e = 0, ff = 0, command = 0;
};

// Output i (every output time is recorded exactly once, in order).
void record(ClosedLoopResult& r, std::size_t i, double t, const Sample& s, const Eigen::Vector2d& z,
            double theta) {
  r.t[i] = t;
  r.y[i] = s.y;
  r.y_ref[i] = s.y_ref;
  r.dilution[i] = s.dilution;
  r.z1[i] = z(0);
  r.z2[i] = z(1);
  r.log_error[i] = s.e;
  r.theta[i] = theta;
  r.feedforward[i] = s.ff;
}

void allocate(ClosedLoopResult& r, std::size_t n) {
  for (auto* v :
       {&r.t, &r.y, &r.y_ref, &r.dilution, &r.z1, &r.z2, &r.log_error, &r.theta, &r.feedforward}) {
    v->resize(n);
  }
}

std::vector<double> output_times(const ClosedLoopOptions& o) {
  long count = static_cast<long>(std::floor(o.horizon / o.output_step + 1e-9));
  std::vector<double> times;
  times.reserve(count + 2);
  for (long i = 0; i <= count; ++i) times.push_back(i * o.output_step);
  if (o.horizon - times.back() > 1e-9 * o.output_step) times.push_back(o.horizon);
  return times;
}

void check_finite(const Sample& s, double t) {
  if (!std::isfinite(s.y) || !std::isfinite(s.e) || !std::isfinite(s.dilution)) {
    throw NumericalError("closed loop: non-finite output at t = " + format_number(t));
  }
}

// A schedule that is not a number at some t is bad input (a formula such as
// sqrt(t - 5) before t = 5), not a failed computation.
double open_loop_command(const ControllerOptions& c, const DilutionBounds& bounds, double t) {
  const double scheduled = (*c.open_loop->dilution)(t);
  if (!std::isfinite(scheduled))
    throw InputError("controller.dilution", c.open_loop->dilution->description(),
                     std::string(std::isnan(scheduled) ? "is not a number (NaN)" : "is infinite") +
                         " at t = " + format_number(t) +
                         "; the open-loop schedule must be a finite number for every t in [0, "
                         "horizon]");
  return std::clamp(scheduled, bounds.min, bounds.max);
}

// theta~ on the accepted steps so far (the dense output of each step).
class History {
 public:
  template <class S>
  void add(double t0, double h, const std::array<S, 5>& dense) {
    starts_.push_back(t0);
    steps_.push_back(h);
    coefficients_.push_back(
        {dense[0](kTheta), dense[1](kTheta), dense[2](kTheta), dense[3](kTheta), dense[4](kTheta)});
  }
  double theta(double t) const {  // 0 <= t <= end of the last step
    auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
    std::size_t i = it == starts_.begin() ? 0 : static_cast<std::size_t>(it - starts_.begin()) - 1;
    double s = std::clamp((t - starts_[i]) / steps_[i], 0.0, 1.0);
    return dopri5::interpolate(coefficients_[i], s);
  }

 private:
  std::vector<double> starts_, steps_;
  std::vector<std::array<double, 5>> coefficients_;
};

template <int N>
class FactoredLoop {
 public:
  using State = StateOf<N>;
  static constexpr bool kFull = N == kLong;  // actuator and production states present

  FactoredLoop(const FactoredPlant& plant, const YieldReference& reference,
               const ControllerOptions& controller, const DilutionBounds& bounds,
               const ClosedLoopOptions& options)
      : plant_(plant),
        reference_(reference),
        c_(controller),
        bounds_(bounds),
        o_(options),
        noise_(options.measurement.seed) {}

  bool sampled() const { return c_.sample_period > 0; }
  const History& history() const { return history_; }
  History& history() { return history_; }

  // The plant output and the signals at time t in state w.
  Sample at(double t, const State& w) {
    Sample s;
    const TimeTerms& terms = time_terms(t);
    s.y_ref = terms.y_ref;
    s.ff = terms.ff;
    s.e = terms.log_ratio - w(kTheta);
    s.y = s.y_ref * std::exp(s.e);
    // Without delay the sensor reads e itself (noise enters only at samples).
    s.measured = sampled() ? held_.e : o_.measurement.delay > 0 ? measured_error(t, w) : s.e;
    if (c_.is_open_loop()) {
      s.command = open_loop_command(c_, bounds_, t);
    } else if (sampled()) {
      s.command = held_.command;
    } else {
      s.command = dilution_command(c_.gains, bounds_, s.ff, w(kZ2), s.measured);
    }
    if constexpr (kFull) {
      s.dilution = o_.actuator.active() ? w(kPump) : s.command;
    } else {
      s.dilution = s.command;
    }
    return s;
  }

  State rhs(double t, const State& w) {
    Sample s = at(t, w);
    State dw = State::Zero();
    dw(kTheta) = s.dilution - plant_.scaling_dilution();
    if (!sampled()) {
      dw.template segment<2>(kZ1) =
          observer_derivative(c_.gains, w.template segment<2>(kZ1), s.measured, s.ff, s.command);
    }
    double rate = s.dilution * s.y;
    dw(kHarvest) = rate;
    if constexpr (kFull) {
      dw(kPump) = actuator_rate(o_.actuator, s.command, w(kPump));
      if (o_.production.weight) dw(kRevenue) = (*o_.production.weight)(t)*rate;
      if (o_.production.demand) dw(kMisfit) = std::pow(rate - (*o_.production.demand)(t), 2);
    }
    return dw;
  }

  // Sampled data at t_k = t: the observer steps over the past period with the
  // held input, then the new reading is taken and the new command held.
  void sample(double t, State& w, bool first) {
    Eigen::Vector2d z = w.template segment<2>(kZ1);
    if (!first) z = observer_.step(c_.gains, z, held_.e, held_.ff, held_.command);
    w.template segment<2>(kZ1) = z;
    held_.e = measured_error(t, w);
    if (o_.measurement.noisy()) held_.e += o_.measurement.relative_sd * noise_.next();
    held_.ff = feedforward(reference_, t);
    held_.command = c_.is_open_loop()
                        ? open_loop_command(c_, bounds_, t)
                        : dilution_command(c_.gains, bounds_, held_.ff, z(1), held_.e);
  }
  void prepare_sampling() { observer_ = discretise_observer(c_.gains, c_.sample_period); }

  long evaluations() const { return evaluations_; }

 private:
  // The terms of at() that depend on t alone, kept for the last t: the last two stages of a
  // Dormand-Prince step are both at t + h.
  struct TimeTerms {
    double t = std::numeric_limits<double>::quiet_NaN();
    double y_ref = 0, ff = 0, log_ratio = 0;  // ff = feedforward(), log_ratio = ln(h / y_ref)
  };
  const TimeTerms& time_terms(double t) {
    if (t != last_.t) {
      auto [y_ref, log_derivative] = reference_.value_and_log_derivative(t);
      last_ = {t, y_ref, -log_derivative, log_ratio(t, y_ref)};
    }
    return last_;
  }
  // ln(h(t) / y_ref(t)): one logarithm.
  double log_ratio(double t, double y_ref) {
    ++evaluations_;
    double h = plant_.free_output(t);
    if (!(h > 0)) {
      throw NumericalError("closed loop: plant output not positive at t = " + format_number(t));
    }
    return std::log(h / y_ref);
  }
  // e = ln y - ln y_ref = ln(h(t) / y_ref(t)) - theta~.
  double log_error(double t, double theta, double y_ref) { return log_ratio(t, y_ref) - theta; }
  // e_m = ln y(t - delay) - ln y_ref(t - delay), without the noise.
  double measured_error(double t, const State& w) {
    double delay = o_.measurement.delay;
    double s = std::max(t - delay, 0.0);
    double theta = delay > 0 ? (s > 0 ? history_.theta(s) : 0.0) : w(kTheta);
    return log_error(s, theta, reference_.value(s));
  }

  const FactoredPlant& plant_;
  const YieldReference& reference_;
  const ControllerOptions& c_;
  DilutionBounds bounds_;
  const ClosedLoopOptions& o_;
  History history_;
  NoiseSequence noise_;
  DiscreteObserver observer_;
  Held held_;
  TimeTerms last_;
  long evaluations_ = 0;
};

// Where steps must land: sampling instants, the delay, open-loop table nodes.
class Breakpoints {
 public:
  Breakpoints(const ControllerOptions& c, const ClosedLoopOptions& o) : period_(c.sample_period) {
    if (o.measurement.delay > 0) fixed_.push_back(o.measurement.delay);
    if (c.is_open_loop()) {
      for (double b : c.open_loop->dilution->breakpoints(0.0, o.horizon)) fixed_.push_back(b);
    }
    fixed_.push_back(o.horizon);
    std::sort(fixed_.begin(), fixed_.end());
  }
  // The first breakpoint after t.
  double after(double t) const {
    double eps = 1e-12 * (1 + std::abs(t));
    double next = *std::upper_bound(fixed_.begin(), fixed_.end(), t + eps);
    if (period_ > 0) next = std::min(next, (std::floor((t + eps) / period_) + 1) * period_);
    return next;
  }
  bool is_sample(double t) const {
    if (!(period_ > 0)) return false;
    double k = std::round(t / period_);
    return std::abs(t - k * period_) <= 1e-12 * (1 + std::abs(t));
  }

 private:
  double period_;
  std::vector<double> fixed_;
};

template <int N>
StateOf<N> initial_state(FactoredLoop<N>& loop, const ControllerOptions& c,
                         const ClosedLoopOptions& o) {
  StateOf<N> w = StateOf<N>::Zero();
  w.template segment<2>(kZ1) = c.observer_initial;
  if (loop.sampled()) {
    loop.prepare_sampling();
    loop.sample(0.0, w, true);
  }
  if constexpr (N == kLong) {
    if (o.actuator.active()) w(kPump) = loop.at(0.0, w).command;
  }
  return w;
}

double max_step(const ControllerOptions& c, const ClosedLoopOptions& o) {
  bool delayed = o.measurement.delay > 0 && !(c.sample_period > 0);
  return delayed ? o.measurement.delay : std::numeric_limits<double>::infinity();
}

template <int N>
void finish_production(ClosedLoopResult& r, const StateOf<N>& w, const ClosedLoopOptions& o) {
  r.harvest = w(kHarvest);
  if constexpr (N == kLong) {
    if (o.production.weight) r.revenue = w(kRevenue);
    if (o.production.demand) r.demand_misfit = w(kMisfit);
  }
}

// Only the states in use: an actuator, a price or a demand need the long state.
bool needs_long_state(const ClosedLoopOptions& o) {
  return o.actuator.active() || o.production.weight || o.production.demand;
}

template <int N>
ClosedLoopResult factored_loop(const FactoredPlant& plant, const YieldReference& reference,
                               const ControllerOptions& controller, const DilutionBounds& bounds,
                               const ClosedLoopOptions& options) {
  using State = StateOf<N>;
  ClosedLoopResult r;
  FactoredLoop<N> loop(plant, reference, controller, bounds, options);
  const double dstar = plant.scaling_dilution(), h_max = max_step(controller, options);
  const Breakpoints breaks(controller, options);
  const std::vector<double> times = output_times(options);
  allocate(r, times.size());
  std::size_t next_out = 0;
  auto rhs = [&](double t, const State& w) { return loop.rhs(t, w); };
  auto output = [&](double t, const State& w) {
    Sample s = loop.at(t, w);
    check_finite(s, t);
    record(r, next_out++, t, s, w.template segment<2>(kZ1), w(kTheta) + dstar * t);
  };
  State w = initial_state(loop, controller, options);
  output(0.0, w);
  double t = 0, h = std::min({options.output_step, 1e-3, h_max});
  State k1 = rhs(t, w);
  while (next_out < times.size() && t < options.horizon) {
    double target = breaks.after(t), step = std::min({h, target - t, h_max});
    bool lands = step >= target - t;
    auto s = dopri5::step(rhs, t, w, step, k1, options.tolerance);
    if (!s.next.allFinite()) throw NumericalError("closed loop: non-finite state");
    double factor = s.error_norm > 0 ? 0.9 * std::pow(s.error_norm, -0.2) : 5.0;
    if (s.error_norm > 1.0) {
      ++r.rejected_steps;
      h = step * std::clamp(factor, 0.1, 0.9);
      if (h < 1e-14 * (1 + t))
        throw NumericalError("closed loop: step size underflow at t = " + format_number(t) +
                             " (step " + format_number(h) + "): the tolerance " +
                             format_number(options.tolerance) +
                             " cannot be met there in double precision; raise "
                             "simulation.tolerance or shorten simulation.output_step");
      continue;
    }
    double t_new = lands ? target : t + step;
    loop.history().add(t, step, s.dense);
    while (next_out < times.size() && times[next_out] < t_new - 1e-12 * (1 + t_new)) {
      output(times[next_out], dopri5::interpolate(s.dense, (times[next_out] - t) / step));
    }
    t = t_new;
    w = s.next;
    k1 = s.k_last;
    if (lands && breaks.is_sample(t)) loop.sample(t, w, false);
    if (lands) k1 = rhs(t, w);  // the right-hand side may jump at a breakpoint
    if (next_out < times.size() && times[next_out] <= t + 1e-12 * (1 + t)) {
      output(times[next_out], w);
    }
    ++r.steps;
    h = step * std::clamp(factor, 0.2, 5.0);
  }
  while (next_out < times.size()) output(times[next_out], w);  // round-off at T
  finish_production(r, w, options);
  r.output_evaluations = loop.evaluations();
  return r;
}

// Upwind: the production integrals by the scheme's own left-point rule.
struct UpwindProduction {
  const ProductionOptions& options;
  State sums = State::Zero();
  void add(double t, double h, double dilution, double y) {
    double rate = dilution * y;
    sums(kHarvest) += h * rate;
    if (options.weight) sums(kRevenue) += h * (*options.weight)(t)*rate;
    if (options.demand) sums(kMisfit) += h * std::pow(rate - (*options.demand)(t), 2);
  }
};

void require_plain_sensor_and_pump(const ClosedLoopOptions& o) {
  if (o.measurement.noisy() || o.measurement.delay > 0) {
    throw InputError("measurement", "",
                     "the upwind plant runs with an ideal sensor; use the "
                     "characteristics or galerkin plant for noise or delay");
  }
  if (o.actuator.active()) {
    throw InputError("actuator.slew", format_number(o.actuator.slew),
                     "the upwind plant runs with an ideal pump; use the characteristics or "
                     "galerkin plant for a slew limit");
  }
}

void validate_open_loop(const ControllerOptions& c) {
  if (c.is_open_loop() && !c.open_loop->dilution) {
    throw InputError("controller.dilution", "reference",
                     "the reference's dilution needs the planning model's D*: resolve it with "
                     "reference_dilution() first");
  }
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
  // Below about 100 ulps (1e-14) DOPRI5's error estimate is rounding: no step can meet it.
  if (!(o.tolerance >= kMinimumLoopTolerance) || o.tolerance >= 1e-2) {
    throw InputError("simulation.tolerance", format_number(o.tolerance),
                     "must be in [1e-14, 0.01) (a smaller tolerance cannot be met in double "
                     "precision)");
  }
  if (!(o.actuator.slew == ActuatorOptions{}.slew)) validate_actuator(o.actuator);
}

ClosedLoopResult simulate_closed_loop(const FactoredPlant& plant, const YieldReference& reference,
                                      const ControllerOptions& controller,
                                      const DilutionBounds& bounds,
                                      const ClosedLoopOptions& options) {
  validate_closed_loop(options);
  validate_controller(controller);
  validate_measurement(options.measurement, controller.sample_period);
  validate_open_loop(controller);
  if (plant.horizon() < options.horizon * (1 - 1e-12)) {
    throw NumericalError("closed loop: plant prepared for a shorter horizon");
  }
  ClosedLoopResult r = needs_long_state(options)
                           ? factored_loop<kLong>(plant, reference, controller, bounds, options)
                           : factored_loop<kShort>(plant, reference, controller, bounds, options);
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
  validate_open_loop(controller);
  require_plain_sensor_and_pump(options);
  ClosedLoopResult r;
  r.plant = "upwind";
  long substeps = static_cast<long>(std::ceil(options.output_step / plant.max_time_step() - 1e-9));
  double dt = options.output_step / substeps, period = controller.sample_period;
  bool sampled = period > 0;
  DiscreteObserver per_step = discretise_observer(controller.gains, dt);
  DiscreteObserver per_sample = discretise_observer(controller.gains, sampled ? period : dt);
  std::vector<double> times = output_times(options);
  allocate(r, times.size());
  Eigen::Vector2d z = controller.observer_initial;
  double t = 0, theta = 0, next_sample = 0, eps = 1e-9 * dt;
  UpwindProduction production{options.production};
  auto measure = [&](double time) {
    Sample s{};
    s.y = plant.output();
    s.y_ref = reference.value(time);
    s.ff = feedforward(reference, time);
    s.e = s.measured = std::log(s.y) - std::log(s.y_ref);
    s.command = controller.is_open_loop()
                    ? open_loop_command(controller, bounds, time)
                    : dilution_command(controller.gains, bounds, s.ff, z(1), s.e);
    s.dilution = s.command;
    return s;
  };
  Sample held{};
  std::size_t i = 0;
  while (true) {
    Sample s = measure(t);
    if (sampled && t >= next_sample - eps) {
      if (t > 0) {
        z = per_sample.step(controller.gains, z, held.e, held.ff, held.command);
        s = measure(t);
      }
      held = s;
      next_sample += period;
    }
    if (sampled && !controller.is_open_loop()) s.dilution = s.command = held.command;
    check_finite(s, t);
    if (t >= times[i] - eps) {
      record(r, i, times[i], s, z, theta);
      if (++i == times.size()) break;
    }
    double h = std::min(dt, times[i] - t);
    if (!sampled) {
      z = h >= dt - eps ? per_step.step(controller.gains, z, s.e, s.ff, s.dilution)
                        : discretise_observer(controller.gains, h)
                              .step(controller.gains, z, s.e, s.ff, s.dilution);
    }
    production.add(t, h, s.dilution, s.y);
    plant.step(h, s.dilution);
    theta += h * s.dilution;
    t = std::abs(t + h - times[i]) <= eps ? times[i] : t + h;
    ++r.steps;
  }
  finish_production(r, production.sums, options);
  return r;
}

}  // namespace yieldtrack
