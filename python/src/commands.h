// The functions of the Python module: analyze, plan, simulate, certify, tune,
// pipeline, sweep, fit, design_experiment; each returns (dict equal to the file the CLI writes,
// {name: numpy view}).
#pragma once

#include <pybind11/pybind11.h>

namespace yieldtrack::python {

void register_commands(pybind11::module_& m);
void register_objects(pybind11::module_& m);  // references and plants (objects.cpp)
void register_sweep(pybind11::module_& m);    // sweep (sweep.cpp)
void register_fit(pybind11::module_& m);      // fit, design_experiment (fit.cpp)

}  // namespace yieldtrack::python
