// Helpers of the certify/tune CLI tests: run the built CLI, locate examples,
// temporary outputs, read JSON.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace yieldtrack::testing_cli {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Exit code of `yieldtrack ARGUMENTS REDIRECT`.
inline int run(const std::string& arguments, const std::string& redirect = "> /dev/null 2>&1") {
  std::string command = std::string(YIELDTRACK_CLI) + " " + arguments + " " + redirect;
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string example(const std::string& name) {
  return std::string(YIELDTRACK_SOURCE_DIR) + "/examples/paper/" + name;
}

inline fs::path output(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("yieldtrack_cert_cli_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

inline Json read(const fs::path& file) {
  std::ifstream in(file);
  return Json::parse(in);
}

}  // namespace yieldtrack::testing_cli
