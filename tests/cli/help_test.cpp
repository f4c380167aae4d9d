// Every command answers --help with exit code 0, names itself, and shows an
// example line.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

namespace {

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
                                           "plan-reference", "pipeline"));

TEST(ProgramHelp, ListsEveryCommand) {
  const CommandRun help = run("--help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  for (const char* command :
       {"analyze-model", "verify-tracking", "certify", "tune", "plan-reference", "pipeline"}) {
    EXPECT_NE(help.output.find(command), std::string::npos) << command;
  }
}

TEST(ProgramHelp, UnknownCommandIsABadInput) { EXPECT_EQ(run("no-such-command").exit_code, 2); }

}  // namespace
