// The boundary between the study library and the module libyieldtrack_mpi.so
// (study/mpi/mpi_module.cpp, the only code that calls MPI). The module is
// opened with dlopen the first time a process started by an MPI launcher asks
// for its MPI context (study/mpi/mpi_session.cpp), so that a plain
// `yieldtrack sweep` and every other command start without MPI's libraries.
//
// Only plain C data crosses the boundary (ints, and the bytes of a message):
// the sweep's protocol (study/mpi/mpi_distribution.cpp: JSON, threads, the
// results) stays in the library, MPI's state stays in the module. Every
// message goes over MPI_COMM_WORLD; an MPI error aborts the job (MPI's
// default error handler), so the functions return no error codes.
//
// Thread safety: MPI is initialised with MPI_THREAD_SERIALIZED; the functions
// are called by one thread of a process at a time (the one that runs the
// sweep). mpi_module() itself may be called from any thread.
#pragma once

extern "C" {

// What a message holds: text (MPI_CHAR) or case indices (MPI_LONG).
enum YieldtrackMpiType { YIELDTRACK_MPI_TEXT = 0, YIELDTRACK_MPI_INDICES = 1 };

struct YieldtrackMpiFunctions {
  // MPI_Init_thread (serialized), then this process's rank and the job's size.
  void (*initialize)(int* rank, int* size);
  void (*finalize)();
  // Blocking send of `count` elements of `type` to `rank` with `tag`.
  void (*send)(const void* data, int count, int type, int rank, int tag);
  // Is a message with `tag` from `source` (-1: any rank) there? Blocks until
  // one is when `wait` is non-zero. Sets its sender and element count.
  int (*probe)(int source, int tag, int wait, int type, int* sender, int* count);
  // Receives the message probed: `count` elements of `type` from `rank`.
  void (*receive)(void* data, int count, int type, int rank, int tag);
  void (*abort)(int code);  // MPI_Abort on MPI_COMM_WORLD (does not return)
};

}  // extern "C"

namespace yieldtrack::study {

// The module's functions, the module being opened at the first call
// (model/module_loader.h: NumericalError, exit code 1, when it is missing).
const YieldtrackMpiFunctions& mpi_module();

}  // namespace yieldtrack::study
