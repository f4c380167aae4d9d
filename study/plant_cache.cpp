// PlantCache: one build per key, waited for by the other threads.
#include <yieldtrack/study/plant_cache.h>

namespace yieldtrack::study {

template <class T>
std::shared_ptr<const T> PlantCache::get_or_build(Entries<T>& entries, const std::string& key,
                                                  const std::function<T()>& build) {
  std::promise<std::shared_ptr<const T>> promise;
  std::shared_future<std::shared_ptr<const T>> entry;
  bool builder = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries.find(key);
    builder = it == entries.end();
    if (builder) it = entries.emplace(key, promise.get_future().share()).first;
    entry = it->second;
  }
  if (builder) {
    try {
      promise.set_value(std::make_shared<const T>(build()));
    } catch (...) {
      promise.set_exception(std::current_exception());
    }
  }
  return entry.get();  // the builder's exception, if any, for every case of this key
}

std::shared_ptr<const ScenarioAnalysis> PlantCache::get(const std::string& key,
                                                        const Builder& build) {
  return get_or_build(plants_, key, build);
}

std::shared_ptr<const ValidityReport> PlantCache::validity(
    const std::string& key, const std::function<ValidityReport()>& build) {
  return get_or_build(validities_, key, build);
}

std::shared_ptr<const Scenario> PlantCache::base(const std::function<Scenario()>& build) {
  return get_or_build(base_, "", build);
}

std::shared_ptr<const std::string> PlantCache::key(const std::string& name,
                                                   const std::function<std::string()>& make) {
  return get_or_build(keys_, name, make);
}

std::size_t PlantCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return plants_.size();
}

}  // namespace yieldtrack::study
