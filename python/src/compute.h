// Long computations run without the GIL, so other Python threads go on and
// several threads may compute at once: the library is thread-safe (every
// formula has a parser per thread; Ipopt and PLplot sit behind their own
// locks inside the library). Nothing inside f() may touch a Python object:
// callables of a document are sampled into C++ functions when the document
// is built, with the GIL held; a callback that must call Python (progress,
// on_case) takes the GIL back itself.
#pragma once

#include <pybind11/pybind11.h>

namespace yieldtrack::python {

// Runs f() with the GIL released (taken back when f returns or throws).
template <class F>
auto compute(F&& f) {
  pybind11::gil_scoped_release release;
  return f();
}

}  // namespace yieldtrack::python
