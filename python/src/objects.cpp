// References y_ref(t) and plants h(t), usable directly and vectorised over numpy arrays.
#include <pybind11/stl.h>

#include "callable_reference.h"
#include "commands.h"
#include "compute.h"
#include "documents.h"
#include <yieldtrack/io/scenario_json.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/spectrum.h>
#include <yieldtrack/tracker/characteristics_plant.h>
#include <yieldtrack/tracker/galerkin_plant.h>
#include <yieldtrack/tracker/verification.h>

namespace yieldtrack::python {
namespace {

// f(t) for every element of t (same shape), computed without the GIL.
template <class F>
py::array_t<double> map(const py::handle& t, F&& f) {
  py::array in = finite_array(t, "t");
  py::array_t<double> out(std::vector<py::ssize_t>(in.shape(), in.shape() + in.ndim()));
  const double* x = static_cast<const double*>(in.data());
  double* y = out.mutable_data();
  const py::ssize_t n = in.size();
  compute([&] {
    for (py::ssize_t i = 0; i < n; ++i) y[i] = f(x[i]);
    return 0;
  });
  return out;
}

// A number for a number, an array (of t's shape) otherwise.
py::object scalar_or_array(const py::handle& t, py::array_t<double> values) {
  if (values.ndim() == 0 && !py::isinstance<py::array>(t)) {
    return py::float_(*values.data());
  }
  return values;
}

std::shared_ptr<YieldReference> reference_from_dict(const py::object& d,
                                                    const py::object& base_dir) {
  JsonInput input = to_json(d, "reference");
  for (const CallableInput& c : input.callables) {
    if (!is_reference_callable(c.path, "reference"))
      throw InputError(c.path, "<callable>",
                       "a callable is accepted for a formula reference's y and derivative");
  }
  reference_placeholders(input.json, "reference", input.callables);
  const std::filesystem::path dir =
      base_dir.is_none()
          ? std::filesystem::current_path()
          : std::filesystem::path(
                py::str(py::module_::import("os").attr("fspath")(base_dir)).cast<std::string>());
  ReferencePtr reference = io::parse_reference(input.json, dir, "reference");
  substitute_reference(input.callables, "reference", reference, 0.0);
  return std::const_pointer_cast<YieldReference>(reference);
}

// A reference's member function of t >= 0, vectorised.
auto vectorised(double (YieldReference::*f)(double) const) {
  return [f](const YieldReference& r, const py::object& t) {
    return scalar_or_array(t, map(t, [&](double x) {
                             if (x < 0) throw InputError("t", format_number(x), "must be >= 0");
                             return (r.*f)(x);
                           }));
  };
}

std::shared_ptr<const FactoredPlant> make_plant(const ScenarioDocument& doc,
                                                const std::optional<std::string>& name) {
  const Scenario& s = doc.value;
  const std::string plant = name ? *name : s.plant.plant;
  return compute([&]() -> std::shared_ptr<const FactoredPlant> {
    const Equilibrium eq = Equilibrium::compute(s.simulated_model());
    const AgeFunction x0 = resolve_initial_profile(s.initial_profile, eq);
    if (plant == "characteristics") {
      return std::make_shared<CharacteristicsPlant>(eq, x0, s.simulation.horizon,
                                                    s.plant.characteristics);
    }
    if (plant == "galerkin") {
      return std::make_shared<GalerkinPlant>(eq, compute_spectrum(eq), x0, s.simulation.horizon,
                                             s.plant.galerkin);
    }
    throw InputError("plant", plant,
                     "must be characteristics or galerkin (the plants whose input factors out)");
  });
}

}  // namespace

void register_objects(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<YieldReference, std::shared_ptr<YieldReference>>(
      m, "Reference",
      "A yield reference y_ref(t) > 0 for t >= 0 (the scenario's \"reference\" object,\n"
      "or a planned B-spline in ln y_ref). Vectorised: t may be a number or an array.")
      .def_static("from_dict", &reference_from_dict, "reference"_a, "base_dir"_a = py::none(),
                  "From the scenario JSON's reference object, e.g. {'type': 'constant', "
                  "'value': 1}.\nA formula reference's y and derivative may be callables of a "
                  "numpy array of times,\nsampled once on [0, T] (T: the period, the switch "
                  "time or tail_time); without\na derivative, y_ref' is the derivative of y's "
                  "interpolant.")
      .def_static(
          "load",
          [](const py::object& path) {
            return std::const_pointer_cast<YieldReference>(io::parse_reference(
                io::Json{
                    {"type", "file"},
                    {"path",
                     py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>()}},
                std::filesystem::current_path(), "reference"));
          },
          "path"_a, "From a reference file written by plan-reference.")
      .def_property_readonly("type", &YieldReference::type)
      .def("value", vectorised(&YieldReference::value), "t"_a, "y_ref(t)")
      .def("derivative", vectorised(&YieldReference::derivative), "t"_a, "y_ref'(t)")
      .def("log_derivative", vectorised(&YieldReference::log_derivative), "t"_a,
           "v'(t) = y_ref'(t) / y_ref(t), bounded by the validity class (ValidYref):\n"
           "D* - D_max < v'(t) < D* - D_min.");

  py::class_<FactoredPlant, std::shared_ptr<FactoredPlant>>(
      m, "Plant",
      "A plant whose input factors out: y(t) = exp(-int_0^t (D - D*)) h(t) for any input D,\n"
      "with the scaled free output h(t) = e^{-D* t} <p, u[t]> (the input factors out).")
      .def_static(
          "from_scenario",
          [](const ScenarioDocument& doc, const std::optional<std::string>& plant) {
            return std::const_pointer_cast<FactoredPlant>(make_plant(doc, plant));
          },
          "scenario"_a, "plant"_a = py::none(),
          "The scenario's simulated model from its x0 on [0, horizon]: 'characteristics'\n"
          "(exact, renewal equation IDE_psi) or 'galerkin' (section 6, lambda_dot).")
      .def_property_readonly("name", &FactoredPlant::name)
      .def_property_readonly("scaling_dilution", &FactoredPlant::scaling_dilution,
                             "D* of the simulated model")
      .def_property_readonly("horizon", &FactoredPlant::horizon)
      .def(
          "free_output",
          [](const FactoredPlant& p, const py::object& t) {
            return scalar_or_array(t, map(t, [&](double x) {
                                     if (x < 0 || x > p.horizon()) {
                                       throw InputError("t", format_number(x),
                                                        "must be in [0, horizon = " +
                                                            format_number(p.horizon()) + "]");
                                     }
                                     return p.free_output(x);
                                   }));
          },
          "t"_a, "h(t) = e^{-D* t} <p, u[t]> for 0 <= t <= horizon");
}

}  // namespace yieldtrack::python
