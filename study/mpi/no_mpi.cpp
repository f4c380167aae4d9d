// The distribution layer without MPI: one process (built when MPI is not found).
#include <yieldtrack/study/distribution.h>

namespace yieldtrack::study {

MpiContext mpi_context() { return {}; }

void serve_remote_ranks(LocalDistribution&, const std::function<void()>&) {}

void work_for_rank_zero(const std::function<CaseResult(long)>&) {}

}  // namespace yieldtrack::study
