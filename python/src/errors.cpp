#include "errors.h"

#include <yieldtrack/model/errors.h>

namespace yieldtrack::python {

namespace py = pybind11;

namespace {

constexpr const char* kInputErrorDoc =
    "Bad input: a value breaks a rule of yieldtrack's formats or options.\n\n"
    "Attributes: field (the JSON path or option, e.g. 'model.birth_kernel'),\n"
    "value (the offending value as text), rule (what it must satisfy).\n"
    "The command-line program exits with code 2 for the same input.";
constexpr const char* kNumericalErrorDoc =
    "A computation that should have worked did not (a root finder that did not\n"
    "converge, Ipopt failing, a non-finite intermediate). The command-line\n"
    "program exits with code 1 for the same input.";

// Created once at import and owned by the module (the interpreter keeps them alive).
PyObject* input_error_type = nullptr;
PyObject* numerical_error_type = nullptr;

void raise_input_error(const InputError& e) {
  py::object type = py::reinterpret_borrow<py::object>(input_error_type);
  py::object error = type(py::str(e.what()));
  error.attr("field") = py::str(e.field());
  error.attr("value") = py::str(e.value());
  error.attr("rule") = py::str(e.rule());
  PyErr_SetObject(input_error_type, error.ptr());
}

}  // namespace

void register_errors(py::module_& m) {
  input_error_type =
      PyErr_NewExceptionWithDoc("yieldtrack.InputError", kInputErrorDoc, PyExc_ValueError, nullptr);
  numerical_error_type = PyErr_NewExceptionWithDoc("yieldtrack.NumericalError", kNumericalErrorDoc,
                                                   PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::handle(input_error_type));
  m.add_object("NumericalError", py::handle(numerical_error_type));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const NumericalError& e) {
      PyErr_SetString(numerical_error_type, e.what());
    }
  });
}

}  // namespace yieldtrack::python
