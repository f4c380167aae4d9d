// The sweep's MPI layer (built only when MPI is found). Rank 0 owns the
// pending cases: it runs --threads worker threads itself and, on its calling
// thread, answers the other ranks. Each rank runs --threads worker threads
// too and asks for as many cases as it has free threads plus one (so that a
// thread never waits for a message), sending back the results it has; rank 0
// answers with case indices, or with none: stop. Ranks that draw expensive
// cases simply ask less often (dynamic load balancing). A rank's last
// message asks for nothing; a rank that fails says so in its last message.
//
// Messages (MPI_COMM_WORLD): rank r -> 0, tag 1: JSON text
//   {"results": [case, ...], "want": n}   or   {"error": "...", "want": 0}
// 0 -> rank r, tag 2: n' <= n case indices (MPI_LONG); none means stop.
// The messages go through the MPI plugin (study/mpi/mpi_plugin.h).

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "study/mpi/mpi_plugin.h"
#include <yieldtrack/study/distribution.h>

namespace yieldtrack::study {

namespace {

constexpr int kRequestTag = 1;
constexpr int kAssignTag = 2;

Json to_json(const CaseResult& r) {
  return Json{{"index", r.index},
              {"values", r.values},
              {"status", r.status},
              {"message", r.message},
              {"metrics", r.metrics}};
}

CaseResult from_json(const Json& j) {
  CaseResult r;
  r.index = j.at("index").get<long>();
  for (const Json& v : j.at("values")) r.values.push_back(v);
  r.status = j.at("status").get<std::string>();
  r.message = j.at("message").get<std::string>();
  r.metrics = j.at("metrics");
  return r;
}

void send_request(const Json& message) {
  const std::string text = message.dump();
  mpi_plugin().send(text.data(), static_cast<int>(text.size()), YIELDTRACK_MPI_TEXT, 0,
                    kRequestTag);
}

// The next request from any rank (blocking when `wait`), with its sender.
bool receive_request(bool wait, Json& message, int& rank) {
  const YieldtrackMpiFunctions& mpi = mpi_plugin();
  int length = 0;
  if (!mpi.probe(-1, kRequestTag, wait ? 1 : 0, YIELDTRACK_MPI_TEXT, &rank, &length)) return false;
  std::string text(static_cast<std::size_t>(length), '\0');
  mpi.receive(text.data(), length, YIELDTRACK_MPI_TEXT, rank, kRequestTag);
  message = Json::parse(text);
  return true;
}

void send_indices(const std::vector<long>& indices, int rank) {
  mpi_plugin().send(indices.data(), static_cast<int>(indices.size()), YIELDTRACK_MPI_INDICES, rank,
                    kAssignTag);
}

std::vector<long> receive_indices() {
  const YieldtrackMpiFunctions& mpi = mpi_plugin();
  int sender = 0, count = 0;
  mpi.probe(0, kAssignTag, 1, YIELDTRACK_MPI_INDICES, &sender, &count);
  std::vector<long> indices(static_cast<std::size_t>(count));
  mpi.receive(indices.data(), count, YIELDTRACK_MPI_INDICES, 0, kAssignTag);
  return indices;
}

// The worker threads of a rank > 0: cases in, results (as JSON) out.
class CaseThreads {
 public:
  CaseThreads(int threads, const std::function<CaseResult(long)>& run) {
    for (int t = 0; t < threads; ++t) threads_.emplace_back([this, &run] { work(run); });
  }
  ~CaseThreads() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    assigned_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  CaseThreads(const CaseThreads&) = delete;
  CaseThreads& operator=(const CaseThreads&) = delete;

  void assign(long index) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      indices_.push_back(index);
    }
    assigned_.notify_one();
  }

  // Waits up to `timeout_ms` for finished cases and takes them; rethrows a
  // worker's error.
  std::vector<Json> take(int timeout_ms) {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                       [&] { return !results_.empty() || error_; });
    if (error_) std::rethrow_exception(error_);
    std::vector<Json> taken = std::move(results_);
    results_.clear();
    return taken;
  }

 private:
  void work(const std::function<CaseResult(long)>& run) {
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex_);
      assigned_.wait(lock, [&] { return closed_ || !indices_.empty(); });
      if (indices_.empty()) return;
      const long index = indices_.front();
      indices_.pop_front();
      lock.unlock();
      try {
        Json result = to_json(run(index));
        lock.lock();
        results_.push_back(std::move(result));
      } catch (...) {
        lock.lock();
        error_ = std::current_exception();
      }
      lock.unlock();
      finished_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable assigned_, finished_;
  std::deque<long> indices_;
  std::vector<Json> results_;
  std::exception_ptr error_;
  bool closed_ = false;
  std::vector<std::thread> threads_;
};

// Asks for cases, runs them, sends the results, until rank 0 says stop.
void work_until_stopped(CaseThreads& workers, int threads) {
  const long capacity = threads + 1;
  long outstanding = 0;
  bool stopped = false;
  Json results = Json::array();
  for (;;) {
    if (!stopped && outstanding < capacity) {
      send_request({{"results", std::move(results)}, {"want", capacity - outstanding}});
      results = Json::array();
      const std::vector<long> indices = receive_indices();
      stopped = indices.empty();
      for (long i : indices) workers.assign(i);
      outstanding += static_cast<long>(indices.size());
      continue;
    }
    if (outstanding == 0) break;
    for (Json& r : workers.take(50)) {
      results.push_back(std::move(r));
      --outstanding;
    }
  }
  send_request({{"results", std::move(results)}, {"want", 0}});
}

}  // namespace

RemoteRanks::RemoteRanks() : running_(mpi_context().size - 1) {}

// Tells every rank still running to stop and waits for its last message;
// an error here (a message that does not parse) aborts the whole job.
RemoteRanks::~RemoteRanks() {
  try {
    while (running_ > 0) {
      Json message;
      int rank = 0;
      receive_request(true, message, rank);
      if (message.value("want", 0L) > 0)
        send_indices({}, rank);
      else
        --running_;
    }
  } catch (const std::exception& e) {
    std::cerr << "yieldtrack: error: stopping the MPI ranks failed: " << e.what() << "\n";
    mpi_plugin().abort(1);
  }
}

void RemoteRanks::serve(LocalDistribution& local, const std::function<void()>& poll) {
  while (running_ > 0) {
    Json message;
    int rank = 0;
    if (!receive_request(false, message, rank)) {
      poll();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    for (const Json& r : message.at("results")) local.finish(from_json(r));
    const long want = message.at("want").get<long>();
    if (want == 0) --running_;
    if (message.contains("error"))
      throw std::runtime_error("MPI rank " + std::to_string(rank) +
                               " failed: " + message.at("error").get<std::string>());
    std::vector<long> indices;
    while (static_cast<long>(indices.size()) < want)
      if (const std::optional<long> next = local.next())
        indices.push_back(*next);
      else
        break;
    if (want > 0) send_indices(indices, rank);
  }
}

void work_for_rank_zero(const std::function<CaseResult(long)>& run, int threads) {
  CaseThreads workers(threads, run);
  try {
    work_until_stopped(workers, threads);
  } catch (const std::exception& e) {
    send_request({{"results", Json::array()}, {"error", e.what()}, {"want", 0}});
    throw;
  }
}

}  // namespace yieldtrack::study
