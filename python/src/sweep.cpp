// sweep(): study::run_sweep from Python. The cases run on C++ worker threads
// without the GIL; on_case and progress are called on the calling thread
// with the GIL taken back, and an exception they raise stops the sweep (the
// workers finish their running cases and are joined) and reaches the caller;
// so does Ctrl-C (KeyboardInterrupt), checked after each batch of cases.
#include <pybind11/stl.h>

#include <filesystem>

#include "commands.h"
#include "compute.h"
#include "documents.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/sweep.h>

namespace yieldtrack::python {
namespace {

namespace fs = std::filesystem;

// One finished case as the row of cases.csv: case, values by path, status, message, metrics.
py::dict case_dict(const study::SweepSpec& spec, const study::CaseResult& c) {
  py::dict values;
  for (std::size_t i = 0; i < spec.vary.size() && i < c.values.size(); ++i)
    values[py::str(spec.vary[i].path)] = from_json(c.values[i]);
  py::dict d;
  d["case"] = c.index;
  d["values"] = values;
  d["status"] = c.status;
  d["message"] = c.message;
  d["metrics"] = from_json(c.metrics);
  return d;
}

// A callback option: None, or a callable (InputError naming the option otherwise).
std::shared_ptr<py::object> callback(const py::object& f, const char* field) {
  if (f.is_none()) return nullptr;
  if (!PyCallable_Check(f.ptr())) throw InputError(field, brief_repr(f), "must be a callable");
  return std::make_shared<py::object>(f);
}

study::SweepOptions sweep_options(const SweepDocument& doc, const py::object& out_dir, int threads,
                                  bool resume, bool figures) {
  study::SweepOptions o;
  o.out_dir = py::str(py::module_::import("os").attr("fspath")(out_dir)).cast<std::string>();
  o.threads = threads;
  o.resume = resume;
  o.figures = figures;
  study::validate(o, doc.value, doc.base_dir);  // the library's rules, named as the keywords
  return o;
}

void check_case_limit(const study::SweepSpec& spec, bool allow_many_cases) {
  const long cases = spec.case_count();
  if (!allow_many_cases && cases > study::kDefaultCaseLimit)
    throw InputError(spec.design == study::Design::kGrid ? "vary" : "samples",
                     std::to_string(cases),
                     "more than " + std::to_string(study::kDefaultCaseLimit) +
                         " cases; pass allow_many_cases=True to run them");
}

py::tuple sweep(const SweepDocument& doc, const py::object& out_dir, int threads, bool resume,
                bool figures, const py::object& on_case, const py::object& progress,
                bool allow_many_cases) {
  check_case_limit(doc.value, allow_many_cases);
  study::SweepOptions o = sweep_options(doc, out_dir, threads, resume, figures);
  const study::SweepSpec& spec = doc.value;
  if (auto f = callback(on_case, "on_case")) {
    o.on_case = [f, &spec](const study::CaseResult& c) {
      py::gil_scoped_acquire gil;
      (*f)(case_dict(spec, c));
    };
  }
  // After each batch of cases: a pending signal (Ctrl-C) stops the sweep like an
  // exception of a callback, then the user's progress callback, if any.
  o.progress = [f = callback(progress, "progress")](const study::SweepProgress& p) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    using namespace pybind11::literals;
    if (f)
      (*f)(py::dict("done"_a = p.done, "total"_a = p.total, "seconds"_a = p.seconds,
                    "eta_seconds"_a = p.eta_seconds));
  };
  const study::SweepSummary s = compute([&] { return study::run_sweep(spec, o); });
  py::dict extra;
  extra["run"] = s.run;
  extra["resumed"] = s.resumed;
  extra["seconds"] = s.seconds;
  extra["ranks"] = s.ranks;
  extra["plants_built"] = s.plants_built;
  py::list files;
  for (const std::string& name : s.files) files.append((o.out_dir / name).string());
  extra["files"] = files;
  extra["out_dir"] = o.out_dir.string();
  return py::make_tuple(from_json(io::read_json_file(o.out_dir / "summary.json")), extra);
}

}  // namespace

void register_sweep(py::module_& m) {
  using namespace pybind11::literals;
  m.def("_sweep", &sweep, "sweep"_a, "out_dir"_a, "threads"_a = 1, "resume"_a = false,
        "figures"_a = true, "on_case"_a = py::none(), "progress"_a = py::none(),
        "allow_many_cases"_a = false);
}

}  // namespace yieldtrack::python
