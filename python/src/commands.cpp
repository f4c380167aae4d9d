#include "commands.h"

#include <pybind11/stl.h>

#include <chrono>
#include <optional>

#include "compute.h"
#include "documents.h"
#include "errors.h"
#include <yieldtrack/io/analysis_json.h>
#include <yieldtrack/io/command_json.h>
#include <yieldtrack/io/reference_json.h>
#include <yieldtrack/io/scenario_blocks.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/model_analysis.h>
#include <yieldtrack/report/summary.h>
#include <yieldtrack/tracker/robust_verification.h>
#include <yieldtrack/workflow/pipeline.h>

namespace yieldtrack::python {
namespace {

py::dict run_series(const ClosedLoopResult& run, const py::handle& keep) {
  py::dict series;
  series["t"] = view(run.t, keep);
  series["y"] = view(run.y, keep);
  series["y_ref"] = view(run.y_ref, keep);
  series["dilution"] = view(run.dilution, keep);
  series["z1"] = view(run.z1, keep);
  series["z2"] = view(run.z2, keep);
  series["log_error"] = view(run.log_error, keep);
  series["theta"] = view(run.theta, keep);
  series["feedforward"] = view(run.feedforward, keep);
  return series;
}

std::optional<AgeFunction> initial_profile(const py::object& x0, const AgeModel& model) {
  if (x0.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(x0)) {
    return AgeFunction::formula(x0.cast<std::string>(), model.constants, "initial_profile");
  }
  if (PyCallable_Check(x0.ptr())) return sample_callable(x0, model.age_max, "initial_profile");
  throw InputError("initial_profile", brief_repr(x0),
                   "must be a formula string in a or a callable of a numpy array of ages");
}

SpectrumOptions spectrum_box(const py::object& box) {
  SpectrumOptions o;
  if (box.is_none()) return o;
  py::array v = finite_array(box, "spectrum_box");
  if (v.size() != 3) {
    throw InputError("spectrum_box", brief_repr(box),
                     "must be three numbers (re_min, re_max, im_max)");
  }
  const double* x = static_cast<const double*>(v.data());
  o.re_min = x[0], o.re_max = x[1], o.im_max = x[2];
  return o;
}

py::tuple analyze(const ModelDocument& model, const py::object& x0, bool make_compatible,
                  const py::object& box) {
  ModelAnalysisOptions o;
  o.source = model.source;
  o.spectrum = spectrum_box(box);
  o.initial_profile = initial_profile(x0, model.value);
  o.make_compatible = make_compatible;
  const ModelAnalysis r = compute([&] { return analyze_model(model.value, o); });
  if (r.a3 && !r.a3->ok) {
    throw InputError("initial_profile", r.initial_profile->description(), r.a3->message);
  }
  return py::make_tuple(from_json(io::analysis_to_json(r, model.value, model.source)), py::dict());
}

// Seconds on the steady clock (CLOCK_MONOTONIC on Linux, the clock of time.monotonic()).
double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Simulation {
  Scenario scenario;  // the model as given (without the box)
  VerificationResult result;
  Certificate certificate;
};

// The sample of an uncertainty box from the keywords samples=, seed= and
// proof_boxes= (the proof of the rate over the whole box; 0: not tried).
BoxSampleOptions box_sample(int samples, unsigned seed, int proof_boxes) {
  BoxSampleOptions o;
  o.samples = samples, o.seed = seed;
  o.proof.max_boxes = proof_boxes;
  validate(o);  // the library's rules, the fields named as the keywords
  return o;
}

// A scenario with an uncertainty box: the closed loop on its plants (the
// result file's "robust", as verify-tracking writes it) and their
// certificates (certify's "robust").
void simulate_box(const Scenario& boxed, const BoxSampleOptions& sample, io::Json& out,
                  io::Json& certificates) {
  out["robust"] = io::robust_verification_json(verify_over_box(boxed, *boxed.uncertainty, sample));
  certificates = io::robust_certificate_json(
      certify_over_box(boxed, *boxed.uncertainty, ScenarioCertificateOptions{}, sample));
}

py::tuple simulate(const ScenarioDocument& doc, const std::optional<std::string>& plant,
                   bool compare, int samples, unsigned seed, int proof_boxes) {
  const BoxSampleOptions sample = box_sample(samples, seed, proof_boxes);
  Scenario boxed = doc.value;  // the box's plants run on the plant chosen too
  if (plant) boxed.plant.plant = io::require_plant_name(*plant, "plant");
  auto s = std::make_shared<Simulation>();
  s->scenario = boxed;
  s->scenario.uncertainty.reset();
  double started = 0, finished = 0;  // inside the computation, without the GIL
  io::Json certificates;             // null without a box
  const io::Json json = compute([&] {
    started = steady_seconds();
    validate_controller(s->scenario.controller);  // the input's errors before the analysis's
    validate_closed_loop(s->scenario.simulation);
    const std::shared_ptr<const ScenarioAnalysis> analysis = doc.analyses.get(s->scenario);
    s->result = verify_analysed(s->scenario, *analysis, compare);
    s->certificate = certify_verified(s->scenario, s->result, *analysis).certificate;
    io::Json out = io::verification_output_json(s->result, s->scenario, s->certificate);
    if (boxed.uncertainty) simulate_box(boxed, sample, out, certificates);
    finished = steady_seconds();
    return out;
  });
  py::capsule keep = owner(s);
  py::dict series = run_series(s->result.run, keep);
  if (json.contains("robust")) {
    series["robust"] = from_json(json["robust"]);
    series["robust_certificate"] = from_json(certificates);
  }
  series["compute_seconds"] = finished - started;
  series["compute_interval"] = py::make_tuple(started, finished);
  if (s->result.galerkin) {
    series["residual"] = view(s->result.galerkin->residual, keep);
    series["residual_relative"] = view(s->result.galerkin->residual_relative, keep);
  }
  return py::make_tuple(from_json(json), series);
}

CertificateOptions certificate_options(const py::dict& kw) {
  CertificateOptions c;
  auto get = [&](const char* key) -> std::optional<double> {
    if (!kw.contains(key) || kw[key].is_none()) return std::nullopt;
    return finite_number(kw[key], key);
  };
  c.target_fraction = get("target_fraction").value_or(c.target_fraction);
  c.overshoot_deviation = get("overshoot_deviation").value_or(c.overshoot_deviation);
  c.alpha2 = get("alpha2").value_or(c.alpha2);
  c.log10_overshoot_cap = get("overshoot_cap");
  c.sigma = get("sigma");
  c.M = get("M");
  c.alpha1 = get("alpha1");
  validate(c);  // the library's rules, the fields named as the keywords
  return c;
}

py::tuple certify(const ScenarioDocument& doc, bool check_simulation, bool series, int samples,
                  unsigned seed, int proof_boxes, const py::kwargs& kw) {
  for (auto item : kw) {
    const std::string key = py::str(item.first);
    static const char* known[] = {
        "target_fraction", "overshoot_cap", "overshoot_deviation", "sigma", "M",
        "alpha1",          "alpha2"};
    if (std::none_of(std::begin(known), std::end(known), [&](const char* k) { return key == k; }))
      throw InputError(key, "", "unknown option of certify");
  }
  ScenarioCertificateOptions options;
  options.certificate = certificate_options(kw);
  options.check_simulation = check_simulation;
  const BoxSampleOptions robust_options = box_sample(samples, seed, proof_boxes);
  const io::Json json = compute([&] {
    const ScenarioCertificate result = certify_scenario(doc.value, options);
    for (const RejectedParameter& p : result.certificate.rejected_parameters)
      throw InputError(p.name, format_number(p.value), p.rule);  // as the CLI: bad input
    std::optional<RobustCertificate> robust;
    if (doc.value.uncertainty)
      robust = certify_over_box(doc.value, *doc.value.uncertainty, options, robust_options);
    return io::certify_output_json(result, doc.source, series, robust ? &*robust : nullptr);
  });
  return py::make_tuple(from_json(json), py::dict());
}

GainRange gain_range(const py::object& range, const char* field, GainRange fallback) {
  if (range.is_none()) return fallback;
  py::array v = finite_array(range, field);
  if (v.size() != 2) {
    throw InputError(field, brief_repr(range), "must be (min, max)");
  }
  const double* x = static_cast<const double*>(v.data());
  return {x[0], x[1]};
}

// Calls a Python progress callback from inside a computation (takes the GIL).
std::function<void(const std::string&)> progress_callback(const py::object& progress) {
  if (progress.is_none()) return {};
  auto f = std::make_shared<py::object>(progress);
  return [f](const std::string& line) {
    py::gil_scoped_acquire acquire;
    (*f)(line);
  };
}

py::tuple tune(const ScenarioDocument& doc, const std::string& objective, const py::object& gamma,
               const py::object& l1, const py::object& l2, std::optional<int> max_evaluations,
               bool supremum, const py::object& progress) {
  TuningOptions o;
  validate_as_keywords([&] { o = tuning_options(objective); }, "tuning.");
  o.use_supremum = supremum;
  o.gamma = gain_range(gamma, "gamma_range", o.gamma);
  o.l1 = gain_range(l1, "l1_range", o.l1);
  o.l2 = gain_range(l2, "l2_range", o.l2);
  o.max_evaluations = max_evaluations.value_or(o.max_evaluations);
  o.progress = progress_callback(progress);
  validate_as_keywords([&] { validate_tuning(o); }, "tuning.");  // the library's rules
  const io::Json json =
      compute([&] { return io::tuning_output_json(tune_scenario(doc.value, o), doc.source); });
  return py::make_tuple(from_json(json), py::dict());
}

struct Planned {
  PlannedReference planned;
};

py::tuple plan(const PlanDocument& doc, int samples, int max_iterations, double tolerance) {
  PlanOptions options;
  options.max_iterations = max_iterations;
  options.tolerance = tolerance;
  validate(options);  // the library's rules, the fields named as the keywords
  io::check_reference_samples(samples);
  auto p = std::make_shared<Planned>();
  const io::Json json = compute([&] {
    p->planned = io::plan_from_spec(doc.value, options);
    p->planned.summary.require_usable();
    return io::reference_to_json(p->planned, samples);
  });
  py::dict extra;
  extra["report"] = py::str(p->planned.summary.full_report());
  extra["reference"] =
      py::cast(std::const_pointer_cast<YieldReference>(ReferencePtr(p->planned.reference)));
  return py::make_tuple(from_json(json), extra);
}

py::tuple pipeline(const PipelineDocument& doc, const py::object& out_dir, bool csv,
                   const py::object& progress) {
  workflow::PipelineOptions options;
  options.out_dir = py::str(py::module_::import("os").attr("fspath")(out_dir)).cast<std::string>();
  options.csv = csv;
  options.progress = progress_callback(progress);
  auto r = std::make_shared<workflow::PipelineResult>();
  const io::Json json = compute([&] {
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    *r = workflow::run_pipeline(doc.value, options);
    return report::summary_json(r->summary);
  });
  py::capsule keep = owner(r);
  py::dict extra;
  py::dict runs;
  for (const VerificationResult& v : r->verifications)
    runs[py::str(v.run.plant)] = run_series(v.run, keep);
  extra["runs"] = runs;
  extra["files"] = py::cast(r->files);
  extra["reference"] =
      py::cast(std::const_pointer_cast<YieldReference>(ReferencePtr(r->plan.reference)));
  return py::make_tuple(from_json(json), extra);
}

}  // namespace

void register_commands(py::module_& m) {
  using namespace pybind11::literals;
  m.def("_analyze", &analyze, "model"_a, "initial_profile"_a = py::none(),
        "make_compatible"_a = false, "spectrum_box"_a = py::none());
  m.def("_simulate", &simulate, "scenario"_a, "plant"_a = py::none(), "compare"_a = false,
        "samples"_a = 16, "seed"_a = 1u, "proof_boxes"_a = 64);
  m.def("_certify", &certify, "scenario"_a, "check_simulation"_a = false, "series"_a = false,
        "samples"_a = 16, "seed"_a = 1u, "proof_boxes"_a = 64);
  m.def("_tune", &tune, "scenario"_a, "objective"_a = "guaranteed", "gamma_range"_a = py::none(),
        "l1_range"_a = py::none(), "l2_range"_a = py::none(), "max_evaluations"_a = py::none(),
        "supremum"_a = false, "progress"_a = py::none());
  m.def("_plan", &plan, "plan"_a, "samples"_a = 201, "max_iterations"_a = 500,
        "tolerance"_a = 1e-9);
  m.def("_pipeline", &pipeline, "pipeline"_a, "out_dir"_a, "csv"_a = false,
        "progress"_a = py::none());
}

}  // namespace yieldtrack::python
