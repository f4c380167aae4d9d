// Long computations run without the GIL (other Python threads go on), one at
// a time: the library's shared state (formula parsers, Ipopt/MUMPS, PLplot)
// is not yet safe to use from several threads at once, so calls are
// serialised by one lock held for the duration of each computation.
#pragma once

#include <pybind11/pybind11.h>

#include <mutex>

namespace yieldtrack::python {

std::mutex& library_mutex();

// Runs f() with the GIL released and the library lock held.
template <class F>
auto compute(F&& f) {
  pybind11::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(library_mutex());
  return f();
}

}  // namespace yieldtrack::python
