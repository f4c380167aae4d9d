// run_sweep: threads (and MPI ranks) over the pending cases, the journal, the outputs.
#include <chrono>
#include <thread>

#include <yieldtrack/io/input_files.h>
#include <yieldtrack/io/temporary_files.h>
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/design.h>
#include <yieldtrack/study/distribution.h>
#include <yieldtrack/study/journal.h>
#include <yieldtrack/study/sweep.h>
#include <yieldtrack/study/sweep_outputs.h>

namespace yieldtrack::study {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Json parameter_identity(const Parameter& p) {
  return {{"path", p.path},
          {"kind", static_cast<int>(p.kind)},
          {"values", p.values},
          {"first", p.first},
          {"second", p.second}};
}

// The worker threads of this process; joined (after stop) on destruction.
class Workers {
 public:
  Workers(int count, LocalDistribution& cases, const std::function<CaseResult(long)>& run)
      : cases_(cases) {
    for (int t = 0; t < count; ++t)
      threads_.emplace_back([&cases, &run] {
        while (const std::optional<long> i = cases.next()) cases.finish(run(*i));
      });
  }
  ~Workers() {
    cases_.stop();
    for (std::thread& t : threads_) t.join();
  }
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

 private:
  LocalDistribution& cases_;
  std::vector<std::thread> threads_;
};

// Receives finished cases on the calling thread: journal, callback, progress.
class Collector {
 public:
  Collector(Journal& journal, const SweepOptions& options, std::map<long, CaseResult>& results,
            long total)
      : journal_(journal),
        options_(options),
        results_(results),
        total_(total),
        resumed_(static_cast<long>(results.size())) {}

  void accept(std::vector<CaseResult> batch) {
    journal_.record(batch);
    for (CaseResult& r : batch) {
      if (options_.on_case) options_.on_case(r);
      results_[r.index] = std::move(r);
    }
    if (!batch.empty() && options_.progress) options_.progress(progress());
  }
  long received() const { return static_cast<long>(results_.size()) - resumed_; }

 private:
  SweepProgress progress() const {
    SweepProgress p;
    p.done = static_cast<long>(results_.size());
    p.total = total_;
    p.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    if (received() > 0)
      p.eta_seconds =
          p.seconds / static_cast<double>(received()) * static_cast<double>(total_ - p.done);
    return p;
  }

  Journal& journal_;
  const SweepOptions& options_;
  std::map<long, CaseResult>& results_;
  long total_;
  long resumed_;
  Clock::time_point start_ = Clock::now();
};

std::vector<long> pending_cases(long total, const std::map<long, CaseResult>& finished) {
  std::vector<long> pending;
  for (long i = 0; i < total; ++i)
    if (!finished.contains(i)) pending.push_back(i);
  return pending;
}

}  // namespace

std::string sweep_identity(const SweepSpec& spec) {
  Json vary = Json::array();
  for (const Parameter& p : spec.vary) vary.push_back(parameter_identity(p));
  Json identity{{"base", spec.base},
                {"pipeline", spec.pipeline},
                {"vary", vary},
                {"design", design_name(spec.design)},
                {"samples", spec.samples},
                {"seed", spec.seed},
                {"certify", spec.certify}};
  if (spec.box)  // a sweep without a box keeps the identity it had before boxes
    identity["box_sample"] = {{"samples", spec.box_sample.samples}, {"seed", spec.box_sample.seed}};
  return identity.dump();
}

SweepSummary run_sweep(const SweepSpec& spec, const SweepOptions& options) {
  validate(options, spec);
  const auto start = Clock::now();
  const MpiContext mpi = mpi_context();
  const std::vector<std::vector<long>> strata = latin_strata(spec);
  PlantCache plants;
  const std::function<CaseResult(long)> run = [&](long i) {
    return run_case(spec, i, case_values(spec, i, strata), plants);
  };
  SweepSummary summary;
  summary.ranks = mpi.size;
  if (mpi.rank > 0) {
    work_for_rank_zero(run, options.threads);
    summary.writer = false;
    return summary;
  }
  RemoteRanks remote;  // released even when this rank fails (no rank waits forever)
  io::prepare_output_folder("out_dir", options.out_dir);
  for (const char* name : {"cases.csv", "summary.json", "summary.md"})  // left by a killed run
    io::remove_stale_temporaries(options.out_dir / name);
  Journal journal(options.out_dir / "journal.sqlite", sweep_identity(spec), options.resume);
  std::map<long, CaseResult> results = journal.finished();
  summary.cases = spec.case_count();
  summary.resumed = static_cast<long>(results.size());
  LocalDistribution distribution(pending_cases(summary.cases, results));
  Collector collector(journal, options, results, summary.cases);
  {
    Workers workers(options.threads, distribution, run);
    const auto poll = [&] { collector.accept(distribution.take(0)); };
    remote.serve(distribution, poll);
    while (collector.received() < static_cast<long>(distribution.pending()))
      collector.accept(distribution.take(50));
  }
  summary.run = collector.received();
  std::vector<CaseResult> ordered;
  for (auto& [index, r] : results) {
    ++summary.by_status[r.status];
    ordered.push_back(std::move(r));
  }
  if (spec.box) summary.certified_over_box = certified_over_box(ordered);
  summary.files = write_sweep_outputs(spec, ordered, options.out_dir, options.figures);
  summary.plants_built = plants.size();
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace yieldtrack::study
