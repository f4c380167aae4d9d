// Shared by the sweep CLI tests: running `yieldtrack sweep` (optionally
// under a launcher such as mpirun), a small model sweep (each case its own
// plant) and the comparison of two output folders byte for byte.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/study/sweep_fixtures.h"

namespace yieldtrack::testing {

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

// `PREFIX yieldtrack sweep ARGUMENTS` with stdout and stderr.
inline CommandRun run_sweep_command(const std::string& arguments, const std::string& prefix = "") {
  const std::string command =
      prefix + YIELDTRACK_CLI + std::string(" sweep ") + arguments + " 2>&1";
  CommandRun result;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// A Monte Carlo sweep over k0 and gamma of the small scenario: every case
// builds its own plant (k0 differs: the plant model is the paper's without
// its calibrate block, which would overwrite k0), so cases cost alike and
// take long enough to be interrupted. x0 is the plant's equilibrium profile
// (compatible with (BC) for every k0).
inline std::filesystem::path write_model_sweep(const std::filesystem::path& dir, int cases) {
  io::Json json = io::Json::parse(R"({"design": "monte_carlo", "seed": 3, "vary": [
      {"path": "plant_model.constants.k0", "uniform": [1.9, 2.1]},
      {"path": "controller.gamma", "values": [1, 2, 4]}]})");
  json["samples"] = cases;
  json["base"] = small_scenario();
  io::Json plant = io::read_json_file(json["base"]["model"].get<std::string>());
  plant.erase("calibrate");
  json["base"]["plant_model"] = plant;
  json["base"]["initial_profile"] = io::Json::parse(R"({"equilibrium": 1})");
  const std::filesystem::path file = dir / "sweep.json";
  write_text(file, json.dump(2));
  return file;
}

inline void expect_same_outputs(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : {"cases.csv", "summary.json", "summary.md"})
    EXPECT_EQ(read_text(a / file), read_text(b / file)) << file;
}

}  // namespace yieldtrack::testing
