// What an MPI launcher (Open MPI's mpirun, MPICH's mpiexec, Slurm's srun)
// tells the processes it starts, through their environment: that they were
// started by it and how many there are. Read before MPI is initialised, so
// that a plain `yieldtrack sweep` never starts MPI and a build without MPI
// can refuse to run as one of several ranks.
//
// Thread safety: reads the environment only; safe from any thread.
#pragma once

namespace yieldtrack::study {

struct MpiLauncher {
  bool present = false;  // started by an MPI launcher
  int size = 0;          // the number of processes it started; 0 when it does not say
};

MpiLauncher mpi_launcher();

// The error for a process that cannot take part in a run of `size` ranks
// (`why`: built without MPI, or an MPI that sees one rank).
[[noreturn]] void refuse_ranks(int size, const char* why);

}  // namespace yieldtrack::study
