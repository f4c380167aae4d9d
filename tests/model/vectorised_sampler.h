// A scalar function f seen as a VectorisedSampler (y_i = f(x_i)), counting
// its calls when `calls` is given.
#pragma once

#include <cstddef>
#include <vector>

#include <yieldtrack/model/chebyshev_function.h>

namespace yieldtrack::testing {

inline VectorisedSampler vectorised(double (*f)(double), int* calls = nullptr) {
  return [f, calls](const std::vector<double>& x) {
    if (calls) ++*calls;
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = f(x[i]);
    return y;
  };
}

}  // namespace yieldtrack::testing
