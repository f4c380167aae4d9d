// The sweep's MPI layer (built only when MPI is found). Rank 0 owns the
// pending cases: it runs --threads worker threads itself and, on its main
// thread, answers the other ranks: each asks for a case (sending back the
// result of its previous one), runs it and asks again, until rank 0 answers
// "stop". Cases are handed out one at a time, so ranks that draw expensive
// cases simply ask less often (dynamic load balancing). Only the main thread
// of a process calls MPI (MPI_THREAD_FUNNELED).
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/distribution.h>

namespace yieldtrack::study {

namespace {

constexpr int kRequestTag = 1;  // worker -> 0: the previous result (JSON text, or empty)
constexpr int kAssignTag = 2;   // 0 -> worker: a case index, or -1 to stop

// MPI is started only when the process was launched by an MPI starter, so
// that a plain `yieldtrack sweep` does not need one.
bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(name)) return true;
  return false;
}

class MpiSession {
 public:
  MpiSession() {
    if (!launched_by_mpirun()) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &context_.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &context_.size);
    active_ = true;
  }
  ~MpiSession() {
    if (active_) MPI_Finalize();
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  const MpiContext& context() const { return context_; }

 private:
  MpiContext context_;
  bool active_ = false;
};

std::string to_text(const CaseResult& r) {
  return Json{{"index", r.index},
              {"values", r.values},
              {"status", r.status},
              {"message", r.message},
              {"metrics", r.metrics}}
      .dump();
}

CaseResult from_text(const std::string& text) {
  const Json j = Json::parse(text);
  CaseResult r;
  r.index = j.at("index").get<long>();
  for (const Json& v : j.at("values")) r.values.push_back(v);
  r.status = j.at("status").get<std::string>();
  r.message = j.at("message").get<std::string>();
  r.metrics = j.at("metrics");
  return r;
}

std::string receive_text(int source, int tag, MPI_Status& status) {
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  std::string text(static_cast<std::size_t>(length), '\0');
  MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

}  // namespace

MpiContext mpi_context() {
  static const MpiSession session;
  return session.context();
}

void serve_remote_ranks(LocalDistribution& local, const std::function<void()>& poll) {
  const MpiContext mpi = mpi_context();
  int running = mpi.size - 1;
  while (running > 0) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kRequestTag, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) {
      poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const std::string text = receive_text(status.MPI_SOURCE, kRequestTag, status);
    if (!text.empty()) local.finish(from_text(text));
    const std::optional<long> next = local.next();
    long assign = next ? *next : -1;
    MPI_Send(&assign, 1, MPI_LONG, status.MPI_SOURCE, kAssignTag, MPI_COMM_WORLD);
    if (!next) --running;
  }
}

void work_for_rank_zero(const std::function<CaseResult(long)>& run) {
  std::string result;
  for (;;) {
    MPI_Send(result.data(), static_cast<int>(result.size()), MPI_CHAR, 0, kRequestTag,
             MPI_COMM_WORLD);
    long index = -1;
    MPI_Recv(&index, 1, MPI_LONG, 0, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    result = to_text(run(index));
  }
}

}  // namespace yieldtrack::study
