// The boundary between the study library and the MPI plugin
// libyieldtrack_mpi.so (study/mpi/mpi_plugin.cpp, the only code that calls
// MPI). yieldtrack's one plugin: MPI must stay optional at run time, so the
// study library does not link it; the plugin is opened with dlopen the first
// time a process started by an MPI launcher asks for its MPI context
// (study/mpi/mpi_session.cpp), and a plain `yieldtrack sweep`, every other
// command and a Python session that no launcher started never load Open MPI.
//
// Only plain C crosses the boundary: a table of C functions taking ints and
// the bytes of a message, no C++ types and no exceptions (MPI's C functions
// throw none; an MPI error aborts the job, MPI's default error handler, so
// the functions return no error codes). The sweep's protocol
// (study/mpi/mpi_distribution.cpp: JSON, threads, the results) stays in the
// library, MPI's state stays in the plugin.
//
// Where the plugin is looked for (study/mpi/mpi_plugin_loader.cpp,
// docs/sweep.md): the file named by $YIELDTRACK_MPI_PLUGIN if set, else
// beside the program (or shared object) holding the study library, then in
// ../lib/yieldtrack relative to it (the installed layout), then in the
// installation prefix's lib/yieldtrack. A plugin that cannot be opened, or
// one of another version of this table, is a NumericalError (exit code 1)
// that lists every file tried.
//
// Thread safety: MPI is initialised with MPI_THREAD_SERIALIZED; the functions
// are called by one thread of a process at a time (the one that runs the
// sweep). mpi_plugin() itself may be called from any thread.
#pragma once

extern "C" {

// What a message holds: text (MPI_CHAR) or case indices (MPI_LONG).
enum YieldtrackMpiType { YIELDTRACK_MPI_TEXT = 0, YIELDTRACK_MPI_INDICES = 1 };

// The layout of YieldtrackMpiFunctions; a plugin of another layout is refused.
enum { YIELDTRACK_MPI_PLUGIN_VERSION = 1 };

struct YieldtrackMpiFunctions {
  int version;  // YIELDTRACK_MPI_PLUGIN_VERSION of the plugin's build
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

// The plugin's one exported symbol.
const YieldtrackMpiFunctions* yieldtrack_mpi_functions();

}  // extern "C"

namespace yieldtrack::study {

// The plugin's functions, the plugin being opened at the first call.
const YieldtrackMpiFunctions& mpi_plugin();

}  // namespace yieldtrack::study
