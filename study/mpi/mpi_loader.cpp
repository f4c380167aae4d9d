// mpi_module() for the study library: opens libyieldtrack_mpi.so at the first
// call (model/module_loader.h), so that programs load MPI's libraries only in
// a process started by an MPI launcher.
#include "study/mpi/mpi_module.h"
#include <yieldtrack/model/module_loader.h>

namespace yieldtrack::study {

const YieldtrackMpiFunctions& mpi_module() {
  static const YieldtrackMpiFunctions& functions =
      module_table<YieldtrackMpiFunctions>("yieldtrack_mpi", "yieldtrack_mpi_functions");
  return functions;
}

}  // namespace yieldtrack::study
