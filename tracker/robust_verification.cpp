// The closed loop on the plants of an uncertainty box, one run per plant on
// a few threads, the worst figures over them and the band of y.
#include <algorithm>
#include <cmath>
#include <mutex>

#include "tracker/parallel_for.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/tracker/robust_verification.h>

namespace yieldtrack {

namespace {

double total_duration(const std::optional<std::vector<std::pair<double, double>>>& intervals) {
  double total = 0;
  if (intervals)
    for (const auto& [from, to] : *intervals) total += to - from;
  return total;
}

// One plant's figures and its output trajectory (folded into the band, then dropped).
struct BoxPlantTrajectory {
  BoxPlantRun run;
  std::vector<double> t, y;
};

BoxPlantTrajectory run_box_plant(const Scenario& scenario, const Uncertainty& u,
                                 const Constants& at) {
  try {
    VerificationResult r = verify_tracking(scenario_at(scenario, at));
    BoxPlantRun run;
    run.at = at;
    run.final_error = r.run.log_error.empty() ? 0.0 : std::abs(r.run.log_error.back());
    run.settling_time = r.metrics.settling_time;
    run.time_outside_capacity = total_duration(r.production.capacity_violations);
    run.harvest = r.production.harvest;
    run.in_class = r.validity.in_class;
    return {run, std::move(r.run.t), std::move(r.run.y)};
  } catch (const InputError& e) {
    refuse_box_plant(u, at, "run", e);
  }
}

// y_min = min(y_min, y), y_max = max(y_max, y) on the shared output times
// (the first plant folded in sets them).
void fold_into_band(RobustVerification& out, const BoxPlantTrajectory& plant,
                    const Uncertainty& u) {
  if (out.t.empty()) {
    out.t = plant.t, out.y_min = plant.y, out.y_max = plant.y;
    return;
  }
  if (plant.t != out.t) {
    throw NumericalError("the run on the plant at " + plant_text(u, plant.run.at) + " has " +
                         std::to_string(plant.t.size()) + " output times, not the " +
                         std::to_string(out.t.size()) +
                         " of the other plants: no common band of y; check the plant's "
                         "simulation settings");
  }
  for (std::size_t k = 0; k < out.t.size(); ++k) {
    out.y_min[k] = std::min(out.y_min[k], plant.y[k]);
    out.y_max[k] = std::max(out.y_max[k], plant.y[k]);
  }
}

std::string summary_of(const RobustVerification& r, const Uncertainty& u) {
  std::string text = "ran " + std::to_string(r.plants) + " plants (" + std::to_string(r.in_class) +
                     " with the reference in class Y); worst final |ln(y/y_ref)| = " +
                     format_number(r.worst_final_error) + " at " + plant_text(u, r.worst_final_at) +
                     "; ";
  text += r.worst_settling_time ? "latest settling time " + format_number(*r.worst_settling_time)
                                : std::string("no plant settles");
  if (r.never_settled > 0) text += " (" + std::to_string(r.never_settled) + " never settle)";
  text += "; longest time outside capacity " + format_number(r.worst_time_outside_capacity) +
          "; harvest in [" + format_number(r.harvest_lo) + ", " + format_number(r.harvest_hi) +
          "]; a sample of the box, not a proof for it";
  return text;
}

}  // namespace

RobustVerification verify_over_box(const Scenario& scenario, const Uncertainty& u,
                                   const BoxSampleOptions& sample) {
  validate(sample);
  validate(u, scenario.simulated_model());
  const std::vector<Constants> plants = box_plants(u, sample.samples, sample.seed);
  RobustVerification out;
  out.plants = static_cast<int>(plants.size());
  out.each.resize(plants.size());
  std::mutex band;  // min and max do not depend on the order the plants finish in
  for_each_index(out.plants, thread_count(sample.threads, out.plants), [&](int i) {
    const BoxPlantTrajectory plant = run_box_plant(scenario, u, plants[i]);
    out.each[i] = plant.run;
    const std::lock_guard<std::mutex> guard(band);
    fold_into_band(out, plant, u);
  });
  out.harvest_lo = out.harvest_hi = out.each.front().harvest;
  out.worst_final_at = out.each.front().at;
  for (const BoxPlantRun& p : out.each) {
    out.in_class += p.in_class ? 1 : 0;
    if (p.final_error > out.worst_final_error)
      out.worst_final_error = p.final_error, out.worst_final_at = p.at;
    if (!p.settling_time)
      ++out.never_settled;
    else
      out.worst_settling_time = std::max(out.worst_settling_time.value_or(0.0), *p.settling_time);
    out.worst_time_outside_capacity =
        std::max(out.worst_time_outside_capacity, p.time_outside_capacity);
    out.harvest_lo = std::min(out.harvest_lo, p.harvest);
    out.harvest_hi = std::max(out.harvest_hi, p.harvest);
  }
  out.message = summary_of(out, u);
  return out;
}

}  // namespace yieldtrack
