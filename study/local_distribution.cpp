// LocalDistribution: an atomic cursor over the pending cases and a result queue.
#include <chrono>

#include <yieldtrack/study/distribution.h>

namespace yieldtrack::study {

std::optional<long> LocalDistribution::next() {
  const std::size_t i = cursor_.fetch_add(1);
  if (i >= pending_.size()) return std::nullopt;
  return pending_[i];
}

void LocalDistribution::finish(CaseResult result) {
  bool wake = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    results_.push_back(std::move(result));
    ++finished_;
    wake = results_.size() >= kWakeBatch || finished_ >= pending_.size();
  }
  if (wake) ready_.notify_one();
}

std::vector<CaseResult> LocalDistribution::take(int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return !results_.empty(); });
  std::vector<CaseResult> taken(std::make_move_iterator(results_.begin()),
                                std::make_move_iterator(results_.end()));
  results_.clear();
  return taken;
}

}  // namespace yieldtrack::study
