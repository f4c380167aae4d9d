#include "documents.h"

#include <pybind11/stl.h>

#include <limits>

#include "callable_reference.h"
#include <yieldtrack/io/model_json.h>
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/chebyshev_function.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/sampled_reference.h>

namespace yieldtrack::python {
namespace {

template <class D>
const char* callable_rule(const D&) {
  return "a Python callable is accepted for mortality, birth_kernel, output_weight, "
         "initial_profile, a formula reference's y and derivative, and a plan's weight and "
         "demand";
}
const char* callable_rule(const SweepDocument&) {
  return "a sweep's cases are built from JSON on worker threads: give formulas, not Python "
         "callables";
}

// Where a callable of a document goes: the JSON path and the function it replaces.
struct Slot {
  std::string path;
  AgeFunction* function;
  double age_max;            // the callable is sampled on [0, A] (a plan's: see plan_slots)
  bool nonnegative = false;  // a demand (a product outflow)
  double period = 0;         // > 0: repeated with this period beyond [0, period)
};

// Where a callable reference goes: the reference at `path`, covering [0, end].
struct ReferenceSlot {
  std::string path;
  ReferencePtr* reference = nullptr;
  double end = 0;
};

// The plan's time functions: weight w(t) and demand d(t). A periodic plan's are
// sampled on its period and repeated; a transition's on [0, max(horizon, cover)]
// (cover: a pipeline's simulation horizon, where production is measured).
void plan_slots(std::vector<Slot>& slots, const std::string& prefix, PlanRequest& request,
                double cover = 0) {
  const std::string p = prefix.empty() ? "objective." : prefix + ".objective.";
  const bool periodic = request.kind == PlanKind::kPeriodic;
  const double end = periodic ? request.horizon : std::max(request.horizon, cover);
  const double period = periodic ? request.horizon : 0;
  slots.push_back({p + "weight", &request.weight, end, false, period});
  slots.push_back({p + "demand", &request.demand, end, true, period});
}

// A demand is a product outflow: >= 0 on the reader's 1001 samples of [0, horizon].
void require_nonnegative(const AgeFunction& f, double horizon, const std::string& field) {
  for (int i = 0; i <= 1000; ++i) {
    const double t = horizon * i / 1000;
    if (f(t) < 0)
      throw InputError(field, "<callable>",
                       "is " + format_number(f(t)) + " at t = " + format_number(t) +
                           " (a demand is a product outflow and must be >= 0)");
  }
}

void model_slots(std::vector<Slot>& slots, const std::string& prefix, AgeModel& model) {
  const std::string p = prefix.empty() ? "" : prefix + ".";
  slots.push_back({p + "mortality", &model.mortality, model.age_max});
  slots.push_back({p + "birth_kernel", &model.birth_kernel, model.age_max});
  slots.push_back({p + "output_weight", &model.output_weight, model.age_max});
}

// x0 given as a function (not the equilibrium) may be replaced by a callable.
void initial_profile_slots(std::vector<Slot>& slots, InitialProfileSpec& x0, double age_max) {
  if (!x0.function) return;
  slots.push_back({"initial_profile", &*x0.function, age_max});
  slots.push_back({"initial_profile.formula", &*x0.function, age_max});
}

// A model cannot be calibrated once a callable replaced one of its functions.
void reject_calibration(const io::Json& json, const CallableInput& c) {
  const auto dot = c.path.rfind('.');
  const std::string prefix = dot == std::string::npos ? "" : c.path.substr(0, dot);
  const io::Json* model = &json;
  std::string pointer;
  for (char ch : prefix) pointer += ch == '.' ? '/' : ch;
  if (!prefix.empty()) {
    const io::Json::json_pointer at("/" + pointer);
    if (!json.contains(at)) return;
    model = &json.at(at);
  }
  if (model->is_object() && model->contains("calibrate")) {
    throw InputError(prefix.empty() ? "calibrate" : prefix + ".calibrate", "",
                     "cannot calibrate a model whose functions are Python callables; give the "
                     "constant's value instead");
  }
}

void substitute(const JsonInput& input, const std::vector<Slot>& slots, const char* rule) {
  for (const CallableInput& c : input.callables) {
    auto slot =
        std::find_if(slots.begin(), slots.end(), [&](const Slot& s) { return s.path == c.path; });
    if (slot == slots.end()) throw InputError(c.path, "<callable>", rule);
    if (!(slot->age_max > 0))
      throw InputError(c.path, "<callable>",
                       "is sampled on [0, horizon]: give the plan a horizon > 0");
    *slot->function = sample_callable(c.function, slot->age_max, c.path);
    if (slot->nonnegative) require_nonnegative(*slot->function, slot->age_max, c.path);
    if (slot->period > 0) *slot->function = periodic_extension(*slot->function, slot->period);
  }
}

// The reference callables go to their reference; the others to their slots.
void substitute(const JsonInput& input, const std::vector<Slot>& slots,
                const ReferenceSlot& reference, const char* rule) {
  JsonInput rest;
  for (const CallableInput& c : input.callables)
    if (!reference.reference || !is_reference_callable(c.path, reference.path))
      rest.callables.push_back(c);
  substitute(rest, slots, rule);
  if (reference.reference)
    substitute_reference(input.callables, reference.path, *reference.reference, reference.end);
}

void check_callables(const JsonInput& input) {
  for (const CallableInput& c : input.callables) reject_calibration(input.json, c);
}

void parse(const io::Json& json, ModelDocument& d) {
  d.value = build_model(io::parse_model_spec(json, ""));
}
void parse(const io::Json& json, ScenarioDocument& d) {
  d.value = io::parse_scenario(json, d.base_dir);
}
// A plan's rules that need the model's D* wait for the callables (check()).
void parse(const io::Json& json, PlanDocument& d) {
  d.value = io::parse_plan(json, d.base_dir, "", false);
}
void parse(const io::Json& json, PipelineDocument& d) {
  d.value = io::parse_pipeline(json, d.base_dir, d.source, false);
}
// The case limit is checked by sweep() (allow_many_cases), not when the document is read.
void parse(const io::Json& json, SweepDocument& d) {
  d.value = study::parse_sweep_spec(json, d.base_dir, std::numeric_limits<long>::max());
}

std::vector<Slot> slots(ModelDocument& d) {
  std::vector<Slot> out;
  model_slots(out, "", d.value);
  return out;
}
std::vector<Slot> slots(ScenarioDocument& d) {
  std::vector<Slot> out;
  Scenario& s = d.value;
  model_slots(out, "model", s.model);
  if (s.plant_model) model_slots(out, "plant_model", *s.plant_model);
  initial_profile_slots(out, s.initial_profile, s.simulated_model().age_max);
  return out;
}
std::vector<Slot> slots(PlanDocument& d) {
  std::vector<Slot> out;
  model_slots(out, "model", d.value.model);
  plan_slots(out, "", d.value.request);
  return out;
}
std::vector<Slot> slots(PipelineDocument& d) {
  std::vector<Slot> out;
  model_slots(out, "plan.model", d.value.plan.model);
  plan_slots(out, "plan", d.value.plan.request, d.value.simulation.horizon);
  initial_profile_slots(out, d.value.initial_profile, d.value.plan.model.age_max);
  return out;
}

// Only a scenario holds a reference that may be a formula.
template <class D>
ReferenceSlot reference_slot(D&) {
  return {};
}
ReferenceSlot reference_slot(ScenarioDocument& d) {
  return {"reference", &d.value.reference, d.value.simulation.horizon};
}
template <class D>
void placeholders(D&, JsonInput&) {}
void placeholders(ScenarioDocument&, JsonInput& input) {
  if (input.json.is_object() && input.json.contains("reference"))
    reference_placeholders(input.json["reference"], "reference", input.callables);
}

// What is checked once the callables are in place: a plan's request against
// its model's D* (computed from the callables, not from placeholders).
template <class D>
void check(D&) {}
void check(PlanDocument& d) { io::check_plan_request(d.value, ""); }
void check(PipelineDocument& d) { io::check_plan_request(d.value.plan, "plan"); }

// A sweep's cases are built from JSON on worker threads: no slot for a callable.
std::vector<Slot> slots(SweepDocument&) { return {}; }

// A copy of a document's containers (dicts, lists, tuples, numpy arrays); any
// other value, a callable in particular, is kept by reference: the callable
// the user gave is the one called (its state, e.g. a call counter, is theirs).
py::object copy_document(const py::handle& value) {
  if (py::isinstance<py::dict>(value)) {
    py::dict copy;
    for (auto item : value.cast<py::dict>()) copy[item.first] = copy_document(item.second);
    return copy;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    py::list copy;
    for (auto element : value) copy.append(copy_document(element));
    return py::isinstance<py::tuple>(value) ? py::object(py::tuple(copy)) : py::object(copy);
  }
  if (py::isinstance<py::array>(value)) return value.attr("copy")();
  return py::reinterpret_borrow<py::object>(value);
}

template <class D>
std::shared_ptr<D> make_document(const py::object& dict, std::filesystem::path base_dir,
                                 std::string source) {
  if (!py::isinstance<py::dict>(dict)) {
    throw InputError("", brief_repr(dict), "must be a dict");
  }
  auto doc = std::make_shared<D>();
  doc->document = copy_document(dict);
  doc->source = std::move(source);
  doc->base_dir = std::move(base_dir);
  JsonInput input = to_json(doc->document);
  check_callables(input);
  placeholders(*doc, input);
  parse(input.json, *doc);
  substitute(input, slots(*doc), reference_slot(*doc), callable_rule(*doc));
  check(*doc);
  return doc;
}

// Reads a JSON file with the library's reader (its errors name line and column).
py::object read_file(const py::object& path) { return from_json(io::read_json_file(fspath(path))); }

template <class D>
void bind_document(py::module_& m, const char* name, const char* doc) {
  py::class_<D, std::shared_ptr<D>>(m, name, doc)
      .def_static(
          "from_dict",
          [](const py::object& d, const py::object& base_dir) {
            return make_document<D>(
                d,
                std::filesystem::absolute(base_dir.is_none()
                                              ? std::filesystem::current_path()
                                              : std::filesystem::path(fspath(base_dir))),
                "<dict>");
          },
          py::arg("document"), py::arg("base_dir") = py::none(),
          "From the JSON format as a dict; relative file names inside are resolved\n"
          "against base_dir (default: the current folder). Raises InputError.")
      .def_static(
          "load",
          [](const py::object& path) {
            // A bare file name lies in the current folder: its folder is ".", made absolute.
            const std::filesystem::path file = fspath(path);
            return make_document<D>(read_file(path), std::filesystem::absolute(file).parent_path(),
                                    file.string());
          },
          py::arg("path"), "From a JSON file (the format of the command-line program).")
      .def_readonly("source", &D::source, "the file it was read from, or '<dict>'")
      .def(
          "to_dict", [](const D& d) { return copy_document(d.document); },
          "The document as given (a copy; callables kept).")
      .def("_yieldtrack_document", [](const D& d, const std::string& path) {
        (void)path;
        return d.document;
      });
}

}  // namespace

VectorisedSampler python_sampler(const py::object& function, const std::string& field) {
  py::module_ numpy = py::module_::import("numpy");
  return [function, field, numpy](const std::vector<double>& x) {
    py::array_t<double> a(static_cast<py::ssize_t>(x.size()), x.data());
    py::object result = function(a);  // the callable's own exceptions propagate
    py::array_t<double> values;
    try {
      values = numpy.attr("ascontiguousarray")(numpy.attr("broadcast_to")(
          numpy.attr("asarray")(result, "float64"), py::make_tuple(x.size())));
    } catch (const py::error_already_set&) {
      throw InputError(field, brief_repr(result),
                       "must return one number per point (an array shaped like its argument)");
    }
    return std::vector<double>(values.data(), values.data() + values.size());
  };
}

AgeFunction sample_callable(const py::object& function, double age_max, const std::string& field) {
  const VectorisedSampler sampler = python_sampler(function, field);
  const std::string name = py::str(py::getattr(function, "__name__", py::str("callable")));
  return chebyshev_function(sampler, 0.0, age_max, "python:" + name, field);
}

void register_documents(py::module_& m) {
  m.def("_read_json", &read_file, py::arg("path"));
  bind_document<ModelDocument>(
      m, "Model",
      "An age-structured chemostat (PDE), (BC), (OE): mortality mu(a), birth "
      "kernel k(a),\noutput weight p(a) on [0, A], dilution bounds [D_min, "
      "D_max] (the model JSON format).");
  bind_document<ScenarioDocument>(
      m, "Scenario",
      "A tracking scenario (the scenario JSON format of verify-tracking): "
      "model, plant_model,\ninitial_profile x0, reference y_ref, controller "
      "(D_FF)-(D_CL), simulation.");
  bind_document<PlanDocument>(m, "Plan",
                              "A reference-planning request (the plan JSON format of "
                              "plan-reference).");
  bind_document<PipelineDocument>(m, "Pipeline",
                                  "A pipeline: plan, verify on the plants, certify (the pipeline "
                                  "JSON format).");
  bind_document<SweepDocument>(
      m, "Sweep",
      "A design study (the sweep JSON format of `yieldtrack sweep`): a base scenario or\n"
      "pipeline, the parameters to vary (values, range, uniform, normal, lognormal) and the\n"
      "design (grid, monte_carlo, latin_hypercube). Its cases are built from JSON, so the\n"
      "base holds formulas, not Python callables.");
}

}  // namespace yieldtrack::python
