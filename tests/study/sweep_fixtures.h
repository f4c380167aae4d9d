// Small sweeps over the paper's example for the study tests: a base scenario
// with a short horizon, written into a fresh temporary folder.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <yieldtrack/io/json_util.h>

namespace yieldtrack::testing {

namespace fs = std::filesystem;

// clang-format off
inline io::Json small_scenario() {
  return io::Json::parse(R"json({
    "model": ")json" + std::string(YIELDTRACK_SOURCE_DIR) + R"json(/examples/paper/model.json",
    "initial_profile": "1.24810534099089 * exp(-1.3 * a) + 0.0834207165420619 * a * (2 - a)",
    "reference": {"type": "polynomial_transition", "from": 1, "to": 2, "duration": 4},
    "controller": {"gamma": 2, "observer_gains": [4, 8], "observer_initial": [0, 0.5]},
    "simulation": {"plant": "characteristics", "horizon": 6, "output_step": 0.05}
  })json");
}
// clang-format on

// A fresh folder removed on destruction.
struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& name)
      : path(fs::temp_directory_path() /
             ("yieldtrack_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
};

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

}  // namespace yieldtrack::testing
