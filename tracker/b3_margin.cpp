// The certificate's B3 margin and its memo (tracker/b3_margin.h).
#include <algorithm>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/b3_enclosure.h>
#include <yieldtrack/tracker/b3_margin.h>

namespace yieldtrack {

B3Margin b3_margin(const Equilibrium& equilibrium, double sigma) {
  B3Margin margin;
  margin.sigma = sigma;
  const B3Minimum b3 = minimise_b3(equilibrium, sigma);
  margin.lambda = b3.lambda;
  margin.value = b3.value;
  if (!(b3.value < 1)) return margin;
  B3EnclosureOptions options;
  options.width = 0.5 * (1 - b3.value);
  const B3Enclosure enclosure = enclose_b3_integral(equilibrium, sigma, b3.lambda, options);
  margin.error_bound = enclosure.error_bound(b3.value);
  margin.cells = enclosure.cells;
  return margin;
}

B3MarginMemo::B3MarginMemo(std::shared_ptr<const Equilibrium> equilibrium, std::size_t capacity)
    : equilibrium_(std::move(equilibrium)), capacity_(std::max<std::size_t>(capacity, 1)) {}

B3Margin B3MarginMemo::at(double sigma) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = std::find_if(margins_.begin(), margins_.end(),
                                 [sigma](const B3Margin& m) { return m.sigma == sigma; });
    if (it != margins_.end()) return *it;
  }
  const B3Margin margin = b3_margin(*equilibrium_, sigma);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (std::any_of(margins_.begin(), margins_.end(),
                  [sigma](const B3Margin& m) { return m.sigma == sigma; }))
    return margin;  // another thread computed it meanwhile
  if (margins_.size() >= capacity_) margins_.erase(margins_.begin());
  margins_.push_back(margin);
  return margin;
}

}  // namespace yieldtrack
