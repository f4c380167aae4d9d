// How a sweep's cases are distributed: a source of case indices and a sink
// for finished cases. The threads of one process share a LocalDistribution;
// with MPI (study/mpi_distribution.cpp, built only when MPI is found) rank 0
// also serves the other ranks, which compute and send their results back.
//
// Thread safety: next() and finish() may be called from many threads at once.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <yieldtrack/study/case_runner.h>

namespace yieldtrack::study {

// The pending cases, handed out one at a time, and the queue of results.
class LocalDistribution {
 public:
  explicit LocalDistribution(std::vector<long> pending) : pending_(std::move(pending)) {}
  std::optional<long> next();  // the next case to run, none when all are handed out
  void finish(CaseResult result);
  // Waits up to `timeout_ms` for results and takes them (maybe none).
  std::vector<CaseResult> take(int timeout_ms);
  std::size_t pending() const { return pending_.size(); }
  void stop() { cursor_ = pending_.size(); }  // hand out nothing more

 private:
  std::vector<long> pending_;
  std::atomic<std::size_t> cursor_{0};
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<CaseResult> results_;
};

// The MPI layer, when built with it. world_size() is 1 without MPI or when
// not started by mpirun.
struct MpiContext {
  int rank = 0, size = 1;
};
MpiContext mpi_context();  // initialises MPI on first use (thread level funneled)

// Rank 0: serves case indices from `local` to the other ranks and puts their
// results into `local`, until every rank has been told to stop; returns when
// done. `poll` is called between messages (it drains results on rank 0).
void serve_remote_ranks(LocalDistribution& local, const std::function<void()>& poll);
// Ranks > 0: asks rank 0 for cases, runs them with `run`, sends the results.
void work_for_rank_zero(const std::function<CaseResult(long)>& run);

}  // namespace yieldtrack::study
