// The compiled part of the `yieldtrack` Python package (python/yieldtrack/__init__.py
// adds the result classes and the documented functions on top).
#include <pybind11/pybind11.h>

#include "commands.h"
#include "documents.h"
#include "errors.h"

PYBIND11_MODULE(_yieldtrack, m) {
  m.doc() = "yieldtrack: yield-reference planning, tracking verification and certification";
  m.attr("__version__") = YIELDTRACK_VERSION;
  yieldtrack::python::register_errors(m);
  yieldtrack::python::register_documents(m);
  yieldtrack::python::register_objects(m);
  yieldtrack::python::register_commands(m);
  yieldtrack::python::register_sweep(m);
  yieldtrack::python::register_fit(m);
}
