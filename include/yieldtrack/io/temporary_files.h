// The temporary files of the atomic writers (io/json_util.h), never left behind:
//   - while a temporary `<file>.tmp<PID>` is being written it is registered;
//     remove_temporaries_on_interrupt() installs SIGINT and SIGTERM handlers
//     that unlink every registered temporary (unlink is async-signal-safe; the
//     registry is a fixed array of atomically claimed slots, nothing is
//     allocated in the handler), restore the default action and re-raise, so
//     the process still ends as the signal says;
//   - a process killed outright (SIGKILL, a crash) cannot clean up: the next
//     write of the same file, and a command's start (remove_stale_temporaries
//     on its outputs), remove `<file>.tmp<PID>` files whose PID is no live process.
// Only files that match an output's own temporary pattern are touched.
//
// Thread safety: the registry is process-wide by nature (signals are): slots
// are claimed and released with atomic operations, from any thread.
#pragma once

#include <filesystem>
#include <string>

namespace yieldtrack::io {

// The temporary path the atomic writers use for `target` in this process.
std::filesystem::path temporary_path(const std::filesystem::path& target);

// Registers `temporary` for removal on SIGINT/SIGTERM while it lives. When
// every slot is taken the file is not registered (it is still removed on
// errors, and as stale by a later run).
class RegisteredTemporary {
 public:
  explicit RegisteredTemporary(const std::filesystem::path& temporary);
  ~RegisteredTemporary();
  RegisteredTemporary(const RegisteredTemporary&) = delete;
  RegisteredTemporary& operator=(const RegisteredTemporary&) = delete;

 private:
  int slot_ = -1;
};

// Installs the SIGINT/SIGTERM handlers (once; later calls do nothing). The
// program calls it; a library embedding yieldtrack (Python) keeps its own.
void remove_temporaries_on_interrupt();

// Removes `<target>.tmp<PID>` files beside `target` whose PID is not a live
// process; returns how many were removed.
int remove_stale_temporaries(const std::filesystem::path& target);

}  // namespace yieldtrack::io
