// fit() and design_experiment() from Python: the FIT.json and EXPERIMENT.json
// formats as dicts (or file names) through the io/ readers, computed without
// the GIL; the series come back as numpy arrays kept alive by the result.
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>

#include "commands.h"
#include "compute.h"
#include "convert.h"
#include <yieldtrack/io/design_json.h>
#include <yieldtrack/io/fit_json.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::python {
namespace {

namespace fs = std::filesystem;

// The document and the folder its relative paths resolve against.
std::pair<io::Json, fs::path> document_of(const py::object& spec, const py::object& base_dir,
                                          const std::string& what) {
  if (py::isinstance<py::str>(spec) || py::hasattr(spec, "__fspath__")) {
    const fs::path file = fspath(spec);
    return {io::read_json_file(file), file.parent_path()};
  }
  if (!py::isinstance<py::dict>(spec))
    throw InputError(what, brief_repr(spec), "must be a dict in its JSON format or a file name");
  JsonInput input = to_json(spec, "");
  if (!input.callables.empty())
    throw InputError(input.callables.front().path, "<callable>",
                     "a " + what + " takes formulas, not Python callables");
  return {input.json, base_dir.is_none() ? fs::current_path() : fs::path(fspath(base_dir))};
}

py::array_t<double> flags(const std::vector<bool>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) out.mutable_data()[i] = values[i] ? 1.0 : 0.0;
  return out;
}

py::dict experiment_series(const ExperimentFit& x, const py::handle& keep) {
  py::dict d;
  d["source"] = x.source;
  d["t"] = view(x.t, keep);
  d["D"] = view(x.dilution, keep);
  d["y"] = view(x.y, keep);
  d["fitted"] = view(x.fitted, keep);
  d["residuals"] = view(x.residuals, keep);
  d["used"] = flags(x.used).attr("astype")("bool");
  d["curve_t"] = view(x.curve_t, keep);
  d["curve_y"] = view(x.curve_y, keep);
  d["band_low"] = view(x.curve_low, keep);
  d["band_high"] = view(x.curve_high, keep);
  return d;
}

struct FitRun {
  io::FitDocument document;
  FitResult result;
};

py::tuple fit(const py::object& spec, const py::object& base_dir) {
  const auto [json, dir] = document_of(spec, base_dir, "fit");
  auto run = std::make_shared<FitRun>();
  run->document = io::parse_fit(json, dir);
  const io::Json out = compute([&] {
    run->result = yieldtrack::fit(run->document.spec);
    return io::fit_result_json(run->result, run->document);
  });
  py::capsule keep = owner(run);
  py::list experiments;
  for (const ExperimentFit& x : run->result.experiments)
    experiments.append(experiment_series(x, keep));
  py::dict extra;
  extra["experiments"] = experiments;
  return py::make_tuple(from_json(out), extra);
}

struct DesignRun {
  DesignResult result;
};

py::tuple design(const py::object& spec, const py::object& base_dir) {
  const auto [json, dir] = document_of(spec, base_dir, "design");
  const DesignSpec parsed = io::parse_design(json, dir);
  auto run = std::make_shared<DesignRun>();
  const io::Json out = compute([&] {
    run->result = design_experiment(parsed);
    return io::design_result_json(run->result);
  });
  py::capsule keep = owner(run);
  py::dict extra;
  extra["times"] = view(run->result.times, keep);
  extra["equal_times"] = view(run->result.equal_times, keep);
  extra["plan_t"] = view(run->result.plan.t, keep);
  extra["plan_D"] = view(run->result.plan.dilution, keep);
  extra["plan_measure"] = flags(run->result.measure).attr("astype")("bool");
  extra["plan_csv"] = io::design_plan_csv(run->result);
  return py::make_tuple(from_json(out), extra);
}

}  // namespace

void register_fit(py::module_& m) {
  using namespace pybind11::literals;
  m.def("_fit", &fit, "spec"_a, "base_dir"_a = py::none());
  m.def("_design_experiment", &design, "spec"_a, "base_dir"_a = py::none());
}

}  // namespace yieldtrack::python
