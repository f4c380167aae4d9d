// The MPI plugin libyieldtrack_mpi.so: yieldtrack's only calls into MPI,
// behind the plain C functions of study/mpi/mpi_plugin.h, which
// study/mpi/mpi_plugin_loader.cpp opens in a process started by an MPI
// launcher.
//
// Every call goes to MPI's name-shifted entry points, PMPI_* (the MPI
// standard's profiling interface: each MPI function under a second name, in
// every implementation). Debian's sequential MUMPS, which Ipopt links, exports
// a stand-in MPI of its own (MPI_Init, MPI_Comm_rank, MPI_Finalize, MPI_Wtime
// in libdmumps_seq); the program's libraries come first when the dynamic
// linker binds the plugin's calls, so MPI_Comm_rank would be the stand-in's
// (every rank 0) and MPI_Finalize would never reach Open MPI. The stand-in
// has no PMPI_ names.
#include "study/mpi/mpi_plugin.h"

#include <mpi.h>

namespace {

MPI_Datatype datatype(int type) { return type == YIELDTRACK_MPI_INDICES ? MPI_LONG : MPI_CHAR; }

void initialize(int* rank, int* size) {
  int provided = 0;
  PMPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  PMPI_Comm_rank(MPI_COMM_WORLD, rank);
  PMPI_Comm_size(MPI_COMM_WORLD, size);
}

void finalize() { PMPI_Finalize(); }

void send(const void* data, int count, int type, int rank, int tag) {
  PMPI_Send(data, count, datatype(type), rank, tag, MPI_COMM_WORLD);
}

int probe(int source, int tag, int wait, int type, int* sender, int* count) {
  MPI_Status status;
  const int from = source < 0 ? MPI_ANY_SOURCE : source;
  int found = 1;
  if (wait)
    PMPI_Probe(from, tag, MPI_COMM_WORLD, &status);
  else
    PMPI_Iprobe(from, tag, MPI_COMM_WORLD, &found, &status);
  if (!found) return 0;
  *sender = status.MPI_SOURCE;
  PMPI_Get_count(&status, datatype(type), count);
  return 1;
}

void receive(void* data, int count, int type, int rank, int tag) {
  PMPI_Recv(data, count, datatype(type), rank, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

void abort_job(int code) { PMPI_Abort(MPI_COMM_WORLD, code); }

constexpr YieldtrackMpiFunctions kFunctions{
    YIELDTRACK_MPI_PLUGIN_VERSION, initialize, finalize, send, probe, receive, abort_job};

}  // namespace

extern "C" const YieldtrackMpiFunctions* yieldtrack_mpi_functions() { return &kFunctions; }
