// How a sweep's cases are distributed: a source of case indices and a sink
// for finished cases. The threads of one process share a LocalDistribution;
// with MPI (study/mpi/mpi_distribution.cpp, built when MPI is found) rank 0
// also serves the other ranks, which run cases on their own threads and send
// the results back (dynamic load balancing: a rank asks for more as its
// threads become free).
//
// Thread safety: LocalDistribution's next(), finish() and take() may be
// called from many threads at once. The MPI functions are called by one
// thread of a process at a time (the thread that runs run_sweep); every rank
// of the job must call run_sweep, one sweep at a time.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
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
  // Queues a result; wakes a waiting take() once kWakeBatch results are
  // queued or every pending case has finished (fewer wake-ups, fewer commits).
  void finish(CaseResult result);
  static constexpr std::size_t kWakeBatch = 16;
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
  std::size_t finished_ = 0;  // results queued so far
};

// The MPI layer, when built with it. size is 1 without MPI or when not
// started by an MPI launcher (mpirun, mpiexec, srun). A build without MPI
// started as one of several ranks throws InputError (every rank would run
// the whole sweep into the same folder), and so does an MPI build whose
// launcher belongs to another MPI installation (each rank would see size 1).
struct MpiContext {
  int rank = 0, size = 1;
};
MpiContext mpi_context();  // initialises MPI on first use (thread level serialized)

// Rank 0's side of the other ranks. serve() hands out case indices from
// `local` on request and puts the results the ranks send back into `local`,
// until every rank has been told to stop and has sent its last results;
// `poll` is called between messages (it drains results on rank 0). A rank
// that reports a failure makes serve() throw. The destructor releases the
// ranks still running (an exception on rank 0 unwinds through it): each is
// told to stop and waited for, so that no rank waits forever.
class RemoteRanks {
 public:
  RemoteRanks();
  ~RemoteRanks();
  RemoteRanks(const RemoteRanks&) = delete;
  RemoteRanks& operator=(const RemoteRanks&) = delete;
  void serve(LocalDistribution& local, const std::function<void()>& poll);

 private:
  int running_ = 0;  // ranks that have not sent their last message
};

// Ranks > 0: asks rank 0 for cases, runs them on `threads` threads with
// `run`, sends the results back, until rank 0 says stop. An error on this
// rank is reported to rank 0 (which stops the sweep) and rethrown.
void work_for_rank_zero(const std::function<CaseResult(long)>& run, int threads);

}  // namespace yieldtrack::study
