// The MPI launcher's environment: OMPI_COMM_WORLD_SIZE (Open MPI), PMI_SIZE
// (MPICH's Hydra, srun --mpi=pmi2), PMIX_RANK with SLURM_STEP_NUM_TASKS
// (srun --mpi=pmix).
#include "study/mpi/launcher.h"

#include <cstdlib>
#include <string>

#include <yieldtrack/model/errors.h>

namespace yieldtrack::study {

namespace {

int positive_or_zero(const char* text) {
  if (!text) return 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && value > 0 && value < (1L << 30) ? static_cast<int>(value)
                                                                        : 0;
}

}  // namespace

MpiLauncher mpi_launcher() {
  MpiLauncher launcher;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) {
      launcher.present = true;
      launcher.size = positive_or_zero(value);
      return launcher;
    }
  if (std::getenv("PMIX_RANK")) {
    launcher.present = true;
    launcher.size = positive_or_zero(std::getenv("SLURM_STEP_NUM_TASKS"));
  }
  return launcher;
}

void refuse_ranks(int size, const char* why) {
  throw InputError("mpirun", std::to_string(size) + " processes",
                   std::string("this yieldtrack ") + why +
                       ", so every process would run the whole sweep into the same folder; "
                       "run it without mpirun (--threads N), or build yieldtrack with Open MPI "
                       "(libopenmpi-dev) and start it with that MPI's mpirun");
}

}  // namespace yieldtrack::study
