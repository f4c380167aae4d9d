// The module libyieldtrack_mpi.so: yieldtrack's only calls into MPI, behind
// the plain C functions of study/mpi/mpi_module.h, which
// study/mpi/mpi_loader.cpp opens in a process started by an MPI launcher.
#include "study/mpi/mpi_module.h"

#include <mpi.h>

namespace {

MPI_Datatype datatype(int type) { return type == YIELDTRACK_MPI_INDICES ? MPI_LONG : MPI_CHAR; }

void initialize(int* rank, int* size) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
}

void finalize() { MPI_Finalize(); }

void send(const void* data, int count, int type, int rank, int tag) {
  MPI_Send(data, count, datatype(type), rank, tag, MPI_COMM_WORLD);
}

int probe(int source, int tag, int wait, int type, int* sender, int* count) {
  MPI_Status status;
  const int from = source < 0 ? MPI_ANY_SOURCE : source;
  int found = 1;
  if (wait)
    MPI_Probe(from, tag, MPI_COMM_WORLD, &status);
  else
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &found, &status);
  if (!found) return 0;
  *sender = status.MPI_SOURCE;
  MPI_Get_count(&status, datatype(type), count);
  return 1;
}

void receive(void* data, int count, int type, int rank, int tag) {
  MPI_Recv(data, count, datatype(type), rank, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

void abort_job(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

constexpr YieldtrackMpiFunctions kFunctions{initialize, finalize, send, probe, receive, abort_job};

}  // namespace

extern "C" __attribute__((visibility("default"))) const YieldtrackMpiFunctions*
yieldtrack_mpi_functions() {
  return &kFunctions;
}
