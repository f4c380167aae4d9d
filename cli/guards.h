// What every command checks before it computes or writes anything: no output
// overwrites an input (by file identity), output folders exist, and a run
// beyond the resource limits is refused unless --allow-large-run is given.
// Long runs report progress on stderr, and every report says the model's
// units under its title. The checks live in the library
// (io/input_files.h, io/resource_estimate.h); this is the CLI glue.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <yieldtrack/io/input_files.h>
#include <yieldtrack/io/resource_estimate.h>
#include <yieldtrack/model/units.h>

namespace yieldtrack::cli {

inline void check_outputs_of(const std::string& input, const std::vector<io::OutputFile>& outputs) {
  io::check_outputs(io::input_files(input), outputs);
}

inline void add_allow_large_run(CLI::App* command, bool& flag) {
  command->add_flag("--allow-large-run", flag,
                    "run even when the estimated memory (1 GB), output (1 GB of files) or "
                    "work (1e10 operations) limit is exceeded");
}

// The "units: ..." line under a report's title, when the model names units.
inline std::string units_note(const ModelUnits& units, const std::string& indent = "  ") {
  const std::string line = units_line(units);
  return line.empty() ? "" : indent + line + "\n";
}

// Progress lines on stderr ("<command>: [1.20 s] <what>") for a run whose
// estimated work is above the progress threshold; silent otherwise.
class RunProgress {
 public:
  RunProgress(std::string command, const io::ResourceEstimate& estimate)
      : command_(std::move(command)), active_(estimate.work > io::ResourceLimits{}.progress_work) {
    if (active_) step("estimated " + io::describe(estimate));
  }
  void step(const std::string& what) const {
    if (!active_) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "%s: [%.2f s] %s\n", command_.c_str(), seconds, what.c_str());
  }

 private:
  std::string command_;
  bool active_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace yieldtrack::cli
