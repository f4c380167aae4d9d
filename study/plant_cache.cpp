// PlantCache: one build per key, waited for by the other threads.
#include <yieldtrack/study/plant_cache.h>

namespace yieldtrack::study {

std::shared_ptr<const PrecomputedPlant> PlantCache::get(const std::string& key,
                                                        const Builder& build) {
  std::promise<std::shared_ptr<const PrecomputedPlant>> promise;
  Entry entry;
  bool builder = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(key);
    builder = it == entries_.end();
    if (builder) it = entries_.emplace(key, promise.get_future().share()).first;
    entry = it->second;
  }
  if (builder) {
    try {
      promise.set_value(std::make_shared<const PrecomputedPlant>(build()));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return entry.get();  // the builder's exception, if any, for every case of this key
}

std::size_t PlantCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

}  // namespace yieldtrack::study
