// Precomputed plants shared between the cases of a sweep. The plant's free
// output h(t) depends on the simulated model, x0 and the plant settings only
// (tracker/plant.h), so cases that differ in the controller or the
// reference share one PrecomputedPlant (in a ScenarioAnalysis, with B3 when
// the cases are certified): a gain sweep costs one plant and N closed loops. Entries are keyed by
// the JSON text of what the plant depends on and built once, by the first case that needs them. The
// same holds for the validity report (B2) of a reference, which depends on the reference, the
// planning model and the validity options only: a gain sweep checks its reference once. And the
// base scenario itself, parsed once: a case takes from it the blocks that no parameter changes (its
// models, their calibration and formulas, x0, the reference), and the keys of its plant and its
// reference's validity when no parameter changes what they depend on. A base with an
// uncertainty box adds the analysis of each plant of the box (and the reference's validity for
// its D*), shared by the cases' certificates over the box (study/case_box.h).
//
// Thread safety: get(), validity(), base() and key() may be called from many
// threads at once; an entry is built by one of them while the others wait
// for it, and entries are immutable once built.
#pragma once

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <yieldtrack/tracker/scenario_analysis.h>

namespace yieldtrack::study {

class PlantCache {
 public:
  using Builder = std::function<ScenarioAnalysis()>;
  // The plant's analysis for `key` (tracker/scenario_analysis.h), built by
  // `build` if absent. A build that throws throws the same error for every
  // case with that key (it is deterministic).
  std::shared_ptr<const ScenarioAnalysis> get(const std::string& key, const Builder& build);
  // The validity report for `key`, built by `build` if absent (as get()).
  std::shared_ptr<const ValidityReport> validity(const std::string& key,
                                                 const std::function<ValidityReport()>& build);
  // The base scenario, parsed by `build` on first use (as get()).
  std::shared_ptr<const Scenario> base(const std::function<Scenario()>& build);
  // The key named `name`, made by `make` on first use (as get()): a key that
  // is the same for every case is made once.
  std::shared_ptr<const std::string> key(const std::string& name,
                                         const std::function<std::string()>& make);
  std::size_t size() const;  // plants built so far

 private:
  template <class T>
  using Entries = std::map<std::string, std::shared_future<std::shared_ptr<const T>>>;
  template <class T>
  std::shared_ptr<const T> get_or_build(Entries<T>& entries, const std::string& key,
                                        const std::function<T()>& build);
  mutable std::mutex mutex_;
  Entries<ScenarioAnalysis> plants_;
  Entries<ValidityReport> validities_;
  Entries<Scenario> base_;
  Entries<std::string> keys_;
};

}  // namespace yieldtrack::study
