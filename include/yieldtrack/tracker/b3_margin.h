// The certificate's B3 margin at an analysis parameter sigma: the weighted B3
// integral (def_B3 with e^{sigma a}) at its best lambda,
//   I(sigma) = min_lambda int_0^A e^{sigma a} |k~(a) - lambda T(a)/m| da,
// and a proven bound of its quadrature error (model/b3_enclosure.h, the
// enclosure asked to be half as wide as the distance to 1). The certificate
// needs I(sigma) + error_bound < 1.
//
// The margin depends on the plant's equilibrium and sigma only, and costs
// hundreds of cells of outward-rounded interval arithmetic; B3MarginMemo
// remembers the margins of one equilibrium, so that certificates of many
// references or controllers on one plant (a Python Scenario called again, a
// sweep's cases) compute each sigma once.
//
// Thread safety: b3_margin is a pure function. B3MarginMemo::at may be called
// from many threads at once (one lock; a margin is computed outside it, and
// two threads asking for the same new sigma both compute the same value).
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {

struct B3Margin {
  double sigma = 0;
  double lambda = 0;       // the best lambda at sigma (the integral is convex in lambda)
  double value = 0;        // I(sigma), by quadrature
  double error_bound = 0;  // proven |quadrature - true integral| (0 when value >= 1)
  int cells = 0;           // of the enclosure; 0 when value >= 1
  bool holds() const { return value + error_bound < 1; }
};

B3Margin b3_margin(const Equilibrium& equilibrium, double sigma);

class B3MarginMemo {
 public:
  // Remembers up to `capacity` margins of `equilibrium` (the oldest is forgotten first).
  explicit B3MarginMemo(std::shared_ptr<const Equilibrium> equilibrium, std::size_t capacity = 64);
  const Equilibrium& equilibrium() const { return *equilibrium_; }
  // b3_margin(equilibrium(), sigma), remembered.
  B3Margin at(double sigma) const;

 private:
  std::shared_ptr<const Equilibrium> equilibrium_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  mutable std::vector<B3Margin> margins_;  // oldest first
};

}  // namespace yieldtrack
