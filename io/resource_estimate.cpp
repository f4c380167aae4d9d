// Resource estimates of a run from its inputs (io/resource_estimate.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <yieldtrack/io/resource_estimate.h>

namespace yieldtrack::io {
namespace {

std::string field(const std::string& name, double value) {
  return name + " = " + format_number(value);
}

// One part of a run: its cost and the inputs behind it.
ResourceEstimate part(double memory_bytes, double work, std::vector<std::string> fields) {
  return {memory_bytes, work, 0, {{std::move(fields), memory_bytes, work, 0}}};
}

constexpr double kJsonBytesPerNumber = 28, kCsvBytesPerNumber = 25, kFigureBytes = 5e5;

// `series` series of the run's samples in JSON, `columns` in CSV (held in memory too).
ResourceEstimate written(const ClosedLoopOptions& run, int series, int columns, int figures) {
  const double samples = run.horizon / run.output_step + 1;
  const double json = kJsonBytesPerNumber * series * samples;
  const double csv = kCsvBytesPerNumber * columns * samples;
  const double bytes = json + csv + kFigureBytes * figures;
  std::vector<std::string> fields{field("simulation.horizon", run.horizon),
                                  field("simulation.output_step", run.output_step)};
  return {csv, 0, bytes, {{std::move(fields), csv, 0, bytes}}};
}

ResourceEstimate closed_loop(const ClosedLoopOptions& run, const ControllerOptions& controller) {
  const double samples = run.horizon / run.output_step + 1;
  ResourceEstimate e = part(
      12 * 8 * samples, 100 * samples,
      {field("simulation.horizon", run.horizon), field("simulation.output_step", run.output_step)});
  if (controller.sample_period > 0) {
    const double periods = run.horizon / controller.sample_period;
    add(e, part(0, 100 * periods,
                {field("simulation.horizon", run.horizon),
                 field("controller.sample_period", controller.sample_period)}));
  }
  return e;
}

ResourceEstimate characteristics(const CharacteristicsOptions& o, double age_max, double horizon) {
  const double steps = resolved_steps_per_unit_age(o, age_max);
  const double per_age = std::max(age_max * steps, o.degree + 1.0);
  const double nodes = (horizon / age_max + 2) * per_age;
  return part(8 * (2 * nodes + 4 * per_age * o.gauss_points), nodes * per_age * o.gauss_points,
              {field("simulation.steps_per_age", steps), field("simulation.horizon", horizon)});
}

ResourceEstimate galerkin(const GalerkinOptions& o, const ClosedLoopOptions& run) {
  const double basis = 2.0 * o.pairs + 2;
  const double samples = run.horizon / run.output_step + 1;
  return part(8 * (basis * basis + 2 * samples), samples * basis * basis,
              {field("simulation.pairs", o.pairs), field("simulation.horizon", run.horizon)});
}

ResourceEstimate upwind(const UpwindOptions& o, double age_max, double horizon) {
  const double cells = std::max(o.cells, 1);
  const double steps = horizon * cells / (std::max(o.cfl, 1e-300) * age_max);
  return part(48 * cells, 10 * steps * cells,
              {field("simulation.cells", o.cells), field("simulation.horizon", horizon),
               field("simulation.cfl", o.cfl)});
}

ResourceEstimate plant(const std::string& name, const PlantSettings& settings,
                       const ClosedLoopOptions& run, double age_max) {
  if (name == "galerkin") return galerkin(settings.galerkin, run);
  if (name == "upwind") return upwind(settings.upwind, age_max, run.horizon);
  return characteristics(settings.characteristics, age_max, run.horizon);
}

std::string bytes_text(double bytes) {
  char buffer[48];
  if (bytes >= 1e9) {
    std::snprintf(buffer, sizeof buffer, "%.3g GB", bytes / 1e9);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.3g MB", bytes / 1e6);
  }
  return buffer;
}

}  // namespace

void add(ResourceEstimate& total, const ResourceEstimate& more) {
  total.memory_bytes += more.memory_bytes;
  total.work += more.work;
  total.output_bytes += more.output_bytes;
  total.drivers.insert(total.drivers.end(), more.drivers.begin(), more.drivers.end());
}

ResourceEstimate repeated(ResourceEstimate e, int times, const std::string& field) {
  e.work *= times;
  for (ResourceDriver& d : e.drivers) {
    d.work *= times;
    d.fields.push_back(field);
  }
  return e;
}

ResourceEstimate estimate_scenario(const Scenario& s) {
  ResourceEstimate e = closed_loop(s.simulation, s.controller);
  add(e, plant(s.plant.plant, s.plant, s.simulation, s.simulated_model().age_max));
  return e;
}

ResourceEstimate plan(const PlanSpec& spec, int samples, const std::string& prefix) {
  const double nodes = static_cast<double>(spec.request.knots) * spec.request.points_per_span;
  ResourceEstimate e =
      part(8 * nodes * nodes, 100 * nodes * nodes, {field(prefix + "knots", spec.request.knots)});
  add(e, part(8 * 4.0 * samples, 100.0 * samples, {field("--samples", samples)}));
  return e;
}

ResourceEstimate estimate_plan(const PlanSpec& spec, int samples) {
  return plan(spec, samples, "");
}

ResourceEstimate estimate_pipeline(const PipelineSpec& spec) {
  ResourceEstimate e = plan(spec.plan, 201, "plan.");
  for (const std::string& name : spec.plants) {
    add(e, closed_loop(spec.simulation, spec.controller));
    add(e, plant(name, spec.plant_options, spec.simulation, spec.simulated_model().age_max));
  }
  return e;
}

ResourceEstimate estimate_verification_outputs(const Scenario& s, bool csv, int figures) {
  const bool galerkin = s.plant.plant == "galerkin";
  return written(s.simulation, 7 + (galerkin ? 2 : 0), csv ? 7 + (galerkin ? 1 : 0) : 0, figures);
}

ResourceEstimate estimate_pipeline_outputs(const PipelineSpec& spec, bool csv) {
  ResourceEstimate e;
  for (const std::string& name : spec.plants) {
    const bool galerkin = name == "galerkin";
    add(e, written(spec.simulation, 7 + (galerkin ? 2 : 0), csv ? 8 : 0, 0));
  }
  add(e, written(spec.simulation, 0, 0, 3));  // tracking, reference and residual figures
  return e;
}

std::string describe(const ResourceEstimate& e) {
  char work[32];
  std::snprintf(work, sizeof work, "%.2g", e.work);
  const std::string output =
      e.output_bytes > 0 ? ", " + bytes_text(e.output_bytes) + " of output" : "";
  return "about " + bytes_text(e.memory_bytes) + " of memory" + output + " and " + work +
         " operations";
}

void enforce_limits(const ResourceEstimate& e, const ResourceLimits& limits, bool allowed,
                    const std::string& allow_option) {
  if (allowed) return;
  const bool memory = !(e.memory_bytes <= limits.memory_bytes);
  const bool work = !(e.work <= limits.work);
  const bool output = !(e.output_bytes <= limits.output_bytes);
  if (!memory && !work && !output) return;
  std::vector<std::string> named;
  for (const ResourceDriver& d : e.drivers) {
    if (!(d.memory_bytes <= 0.1 * limits.memory_bytes) || !(d.work <= 0.1 * limits.work) ||
        !(d.output_bytes <= 0.1 * limits.output_bytes)) {
      for (const std::string& f : d.fields) {
        if (std::find(named.begin(), named.end(), f) == named.end()) named.push_back(f);
      }
    }
  }
  std::string fields;
  for (const std::string& f : named) fields += (fields.empty() ? "" : ", ") + f;
  throw InputError(fields, "",
                   "the run would need " + describe(e) + ", beyond the limit of " +
                       bytes_text(limits.memory_bytes) + " of memory, " +
                       bytes_text(limits.output_bytes) + " of output and " +
                       format_number(limits.work) + " operations; reduce these inputs, or pass " +
                       allow_option + " to run it anyway");
}

}  // namespace yieldtrack::io
