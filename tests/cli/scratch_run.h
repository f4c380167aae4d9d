// A per-process scratch folder and a runner for the built program that keeps
// its exit code and its combined stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace yieldtrack::testing {

inline std::filesystem::path scratch_folder(const std::string& name) {
  std::filesystem::path p = std::filesystem::temp_directory_path() /
                            ("yieldtrack_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p;
}

struct CliResult {
  int code;
  std::string out;
};

// Runs the shell command COMMAND with its output captured in `folder`/out.txt.
inline CliResult run_command(const std::filesystem::path& folder, const std::string& command) {
  const std::filesystem::path out = folder / "out.txt";
  const int status = std::system((command + " >" + out.string() + " 2>&1").c_str());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// Runs `yieldtrack ARGUMENTS` with its output captured in `folder`/out.txt.
inline CliResult run_cli(const std::filesystem::path& folder, const std::string& arguments) {
  return run_command(folder, std::string(YIELDTRACK_CLI) + " " + arguments);
}

}  // namespace yieldtrack::testing
