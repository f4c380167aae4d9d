// yieldtrack.InputError (a ValueError with .field, .value, .rule) and
// yieldtrack.NumericalError (a RuntimeError), translated from the library's
// InputError and NumericalError. Stateless.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include <yieldtrack/model/errors.h>

namespace yieldtrack::python {

// Runs `validate` (a library rule check); its InputError names the keyword
// argument: the field without `prefix` ("tuning.l1_range" -> "l1_range").
template <class Validate>
void validate_as_keywords(Validate&& validate, const std::string& prefix = "") {
  try {
    validate();
  } catch (const InputError& e) {
    std::string field = e.field();
    if (!prefix.empty() && field.rfind(prefix, 0) == 0) field = field.substr(prefix.size());
    throw InputError(field, e.value(), e.rule());
  }
}

void register_errors(pybind11::module_& m);

}  // namespace yieldtrack::python
