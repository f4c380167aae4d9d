// Temporary files of atomic writes: removed on interrupt and when stale
// (io/temporary_files.h).
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include <yieldtrack/io/temporary_files.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

// States of a slot: free, being filled (not yet seen by the handler), ready.
enum : int { kFree = 0, kFilling = 1, kReady = 2 };
constexpr std::size_t kSlots = 64, kPathBytes = 4096;

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};

std::array<Slot, kSlots>& registry() {
  static std::array<Slot, kSlots> slots;  // process-wide, as signals are
  return slots;
}

extern "C" void unlink_temporaries_and_reraise(int signal_number) {
  for (Slot& slot : registry())
    if (slot.state.load(std::memory_order_acquire) == kReady) ::unlink(slot.path);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

bool is_digits(const std::string& text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
}

bool process_alive(long pid) {
  if (pid <= 0 || pid > 0x3fffffff) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

fs::path temporary_path(const fs::path& target) {
  fs::path temporary = target;
  temporary += ".tmp" + std::to_string(::getpid());
  return temporary;
}

RegisteredTemporary::RegisteredTemporary(const fs::path& temporary) {
  const std::string text = temporary.string();
  if (text.size() >= kPathBytes) return;
  for (std::size_t i = 0; i < kSlots; ++i) {
    Slot& slot = registry()[i];
    int expected = kFree;
    if (!slot.state.compare_exchange_strong(expected, kFilling, std::memory_order_acq_rel))
      continue;
    std::memcpy(slot.path, text.c_str(), text.size() + 1);
    slot.state.store(kReady, std::memory_order_release);
    slot_ = static_cast<int>(i);
    return;
  }
}

RegisteredTemporary::~RegisteredTemporary() {
  if (slot_ >= 0)
    registry()[static_cast<std::size_t>(slot_)].state.store(kFree, std::memory_order_release);
}

void remove_temporaries_on_interrupt() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = unlink_temporaries_and_reraise;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

int remove_stale_temporaries(const fs::path& target) {
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".tmp";
  std::error_code ec;
  fs::directory_iterator it(folder, ec), end;
  int removed = 0;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (!is_digits(pid) || pid.size() > 10 || process_alive(std::stol(pid))) continue;
    std::error_code removal;
    if (fs::remove(it->path(), removal)) ++removed;
  }
  return removed;
}

}  // namespace yieldtrack::io
