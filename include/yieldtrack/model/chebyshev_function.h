// A smooth function on [lo, hi] rebuilt from a vectorised sampler (for
// functions written outside the library, e.g. numpy functions): piecewise
// Chebyshev interpolation at the Chebyshev points of the second kind
// x_j = cos(pi j / n) (mapped to each panel), evaluated by the barycentric
// formula  p(x) = sum_j w_j f_j / (x - x_j) / sum_j w_j / (x - x_j),
// w_j = (-1)^j (halved at both ends). On each panel the degree n doubles
// (16, 32, ...) until the trailing Chebyshev coefficients fall below
// tolerance * max|f|; a panel that does not converge by max_degree is halved.
// The sampler is called once per (panel, degree) tried, with all the points
// at once; evaluation afterwards is O(n) arithmetic, without the sampler.
// Outside [lo, hi] the end values are held (as for tables).
// Thread-safety: the returned AgeFunction is immutable and safe to share;
// the sampler is called only inside chebyshev_function.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <yieldtrack/model/age_function.h>

namespace yieldtrack {

struct ChebyshevOptions {
  double tolerance = 1e-14;  // relative to max |f| on [lo, hi]
  int max_degree = 256;      // per panel
  int max_panels = 64;
};

// Values of the function at the given abscissae (same length, finite).
using VectorisedSampler = std::function<std::vector<double>(const std::vector<double>&)>;

struct ChebyshevSummary {
  int panels = 0;
  int samples = 0;  // abscissae passed to the sampler, in all
  int calls = 0;    // calls of the sampler
  bool converged = true;
};

// InputError(field, ...) when lo >= hi; `summary` (optional) reports the cost.
AgeFunction chebyshev_function(const VectorisedSampler& sampler, double lo, double hi,
                               const std::string& description, const std::string& field,
                               const ChebyshevOptions& options = {},
                               ChebyshevSummary* summary = nullptr);

// The interpolant above and its exact derivative (each panel's polynomial
// differentiated by the differentiation matrix on its nodes): for a function
// given without its derivative, e.g. a reference y(t). Outside [lo, hi] both
// hold their end values. The derivative loses about log10(n^2 / panel width)
// digits against the interpolant's accuracy.
struct ChebyshevPair {
  AgeFunction value, derivative;
};
ChebyshevPair chebyshev_function_and_derivative(const VectorisedSampler& sampler, double lo,
                                                double hi, const std::string& description,
                                                const std::string& field,
                                                const ChebyshevOptions& options = {},
                                                ChebyshevSummary* summary = nullptr);

}  // namespace yieldtrack
