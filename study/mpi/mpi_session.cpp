// MPI for the sweep (built only when MPI is found): initialised on first use,
// and only in a process started by an MPI launcher, which is the only one to
// open the MPI plugin (study/mpi/mpi_plugin.h), so that a plain
// `yieldtrack sweep` needs none; finalised when the program exits.
#include "study/mpi/launcher.h"
#include "study/mpi/mpi_plugin.h"
#include <yieldtrack/study/distribution.h>

namespace yieldtrack::study {

namespace {

class MpiSession {
 public:
  MpiSession() {
    if (!mpi_launcher().present) return;
    mpi_plugin().initialize(&context_.rank, &context_.size);
    active_ = true;
  }
  ~MpiSession() {
    if (active_) mpi_plugin().finalize();
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  const MpiContext& context() const { return context_; }

 private:
  MpiContext context_;
  bool active_ = false;
};

}  // namespace

MpiContext mpi_context() {
  static const MpiSession session;
  const MpiLauncher launcher = mpi_launcher();
  // A launcher of another MPI starts N singletons that all see size 1.
  if (launcher.size > 1 && session.context().size == 1)
    refuse_ranks(launcher.size, "sees one MPI rank (its MPI is not the launcher's)");
  return session.context();
}

}  // namespace yieldtrack::study
