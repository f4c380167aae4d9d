// yieldtrack.InputError (a ValueError with .field, .value, .rule) and
// yieldtrack.NumericalError (a RuntimeError), translated from the library's
// InputError and NumericalError.
#pragma once

#include <pybind11/pybind11.h>

namespace yieldtrack::python {

void register_errors(pybind11::module_& m);

}  // namespace yieldtrack::python
