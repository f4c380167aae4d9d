// Python objects <-> the JSON the io/ readers and writers speak.
// Inputs are the JSON formats as Python values (dict, list, str, int, float,
// bool, None, numpy scalars and arrays, pathlib paths); a Python callable
// stands where a formula is accepted and is recorded by its JSON path.
// Thread-safety: these functions touch Python objects: call them with the GIL held.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include <yieldtrack/io/json_util.h>

namespace yieldtrack::python {

namespace py = pybind11;

// A Python callable found at `path` (e.g. "model.mortality").
struct CallableInput {
  std::string path;
  py::object function;
};

// An input document: its JSON (callables replaced by the formula "1") and the callables.
struct JsonInput {
  io::Json json;
  std::vector<CallableInput> callables;
};

// Converts a Python value; InputError(path, value, rule) for what JSON cannot hold
// (NaN, infinities, keys that are not strings, other objects).
JsonInput to_json(const py::handle& value, const std::string& path = "");
// The Python form of a JSON value (dict, list, str, int, float, bool, None).
py::object from_json(const io::Json& json);

// os.fspath(path) as text (a str or a path-like object).
std::string fspath(const py::handle& path);

// A capsule that keeps a C++ result alive while numpy views of its series exist.
template <class T>
py::capsule owner(std::shared_ptr<T> value) {
  return py::capsule(new std::shared_ptr<T>(std::move(value)),
                     [](void* p) { delete static_cast<std::shared_ptr<T>*>(p); });
}

// repr(value), shortened for error messages.
std::string brief_repr(const py::handle& value);

// A read-only numpy view of `values`; `owner` keeps them alive.
py::array_t<double> view(const std::vector<double>& values, const py::handle& owner);
// A contiguous float64 array of the finite numbers in `values` (any shape, 0-d for a
// number); InputError naming `field` otherwise.
py::array finite_array(const py::handle& values, const std::string& field);
// One finite number (a Python or numpy scalar), InputError naming `field` otherwise.
double finite_number(const py::handle& value, const std::string& field);

}  // namespace yieldtrack::python
