// The distribution layer without MPI: one process (built when MPI is not
// found or -DYIELDTRACK_MPI=OFF). Started by mpirun as one of several
// processes, it refuses to run instead of running the sweep N times.
#include "study/mpi/launcher.h"
#include <yieldtrack/study/distribution.h>

namespace yieldtrack::study {

MpiContext mpi_context() {
  const MpiLauncher launcher = mpi_launcher();
  if (launcher.size > 1) refuse_ranks(launcher.size, "is built without MPI");
  return {};
}

RemoteRanks::RemoteRanks() = default;

RemoteRanks::~RemoteRanks() = default;

void RemoteRanks::serve(LocalDistribution&, const std::function<void()>&) {}

void work_for_rank_zero(const std::function<CaseResult(long)>&, int) {}

}  // namespace yieldtrack::study
