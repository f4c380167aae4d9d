// Every command answers --help with exit code 0, names itself, and shows an
// example; every example line of every help text is run (in a fresh folder
// holding a copy of examples/) and must succeed; --version prints the version.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace help_test {

struct CommandRun {
  int exit_code = -1;
  std::string output;
};

CommandRun run(const std::string& arguments) {
  const std::string command = std::string(YIELDTRACK_CLI) + " " + arguments + " 2>&1";
  CommandRun result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class CommandHelp : public ::testing::TestWithParam<const char*> {};

TEST_P(CommandHelp, RunsAndShowsAnExample) {
  const CommandRun help = run(std::string(GetParam()) + " --help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  EXPECT_NE(help.output.find(GetParam()), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("xample"), std::string::npos) << "no example line:\n" << help.output;
  EXPECT_EQ(help.output.find("not built yet"), std::string::npos) << help.output;
}

INSTANTIATE_TEST_SUITE_P(AllCommands, CommandHelp,
                         ::testing::Values("analyze-model", "verify-tracking", "certify", "tune",
                                           "plan-reference", "pipeline", "fit",
                                           "design-experiment"));

// The lines "  yieldtrack ..." that follow "Example:" in a help text.
std::vector<std::string> example_lines(const std::string& help) {
  std::vector<std::string> lines;
  std::istringstream in(help);
  std::string line;
  bool in_example = false;
  while (std::getline(in, line)) {
    if (line.find("Example") != std::string::npos) {
      in_example = true;
      continue;
    }
    if (in_example && line.rfind("  yieldtrack ", 0) == 0) {
      lines.push_back(line.substr(std::string("  yieldtrack ").size()));
    } else {
      in_example = false;
    }
  }
  return lines;
}

TEST_P(CommandHelp, EveryExampleRuns) {
  const std::vector<std::string> examples =
      example_lines(run(std::string(GetParam()) + " --help").output);
  ASSERT_FALSE(examples.empty());
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
                       ("yieldtrack_help_" + std::to_string(::getpid()) + "_" + GetParam());
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(fs::path(YIELDTRACK_SOURCE_DIR) / "examples", dir / "examples",
           fs::copy_options::recursive);
  for (const std::string& example : examples) {
    const CommandRun r = run("--version > /dev/null && cd '" + dir.string() + "' && " +
                             YIELDTRACK_CLI + " " + example);
    EXPECT_EQ(r.exit_code, 0) << "yieldtrack " << example << "\n" << r.output;
  }
  fs::remove_all(dir);
}

// The version in the top-level CMakeLists.txt: project(yieldtrack VERSION x.y.z ...).
std::string project_version() {
  std::ifstream in(std::string(YIELDTRACK_SOURCE_DIR) + "/CMakeLists.txt");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str(), key = "project(yieldtrack VERSION ";
  const std::size_t at = s.find(key);
  if (at == std::string::npos) return "?";
  const std::size_t from = at + key.size(), to = s.find_first_not_of("0123456789.", from);
  return to == from ? "?" : s.substr(from, to - from);
}

TEST(ProgramHelp, VersionIsTheProjectVersion) {
  const CommandRun r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "yieldtrack " + project_version() + "\n");
}

TEST(ProgramHelp, ItsExampleRuns) {
  const std::vector<std::string> examples = example_lines(run("--help").output);
  ASSERT_EQ(examples.size(), 1u);
  const CommandRun r = run("--version > /dev/null && cd '" + std::string(YIELDTRACK_SOURCE_DIR) +
                           "' && " + YIELDTRACK_CLI + " " + examples[0]);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(ProgramHelp, ListsEveryCommand) {
  const CommandRun help = run("--help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  for (const char* command :
       {"analyze-model", "verify-tracking", "certify", "tune", "plan-reference", "pipeline"}) {
    EXPECT_NE(help.output.find(command), std::string::npos) << command;
  }
}

TEST(ProgramHelp, UnknownCommandIsABadInput) { EXPECT_EQ(run("no-such-command").exit_code, 2); }

}  // namespace help_test
