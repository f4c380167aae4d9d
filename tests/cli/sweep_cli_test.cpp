// `yieldtrack sweep` end to end: bad input exits 2 naming the field and
// writes nothing; a sweep killed with SIGKILL and resumed ends with the files
// of an uninterrupted run; --threads does not change the files (MPI ranks:
// sweep_mpi_cli_test.cpp).
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "tests/cli/sweep_cli_util.h"

namespace yieldtrack {
namespace {

namespace fs = std::filesystem;

using testing::CommandRun;
using testing::expect_same_outputs;
using testing::write_model_sweep;

CommandRun run(const std::string& arguments) { return testing::run_sweep_command(arguments); }

long journal_rows(const fs::path& file) {
  if (!fs::exists(file)) return 0;
  sqlite3* db = nullptr;
  long rows = 0;
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(db, 2000);
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db, "select count(*) from cases", -1, &s, nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW)
      rows = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
  }
  sqlite3_close(db);
  return rows;
}

TEST(SweepCli, BadInputExitsTwoNamingTheFieldAndWritesNothing) {
  testing::ScratchDir dir("sweep_cli_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"([{"path": "controller.nope", "values": [1]}])", "vary[0]"},
      {R"([{"path": "controller.gamma", "values": ["x"]}])", "vary[0].values[0]"},
      {R"([{"path": "controller.gamma", "range": [3, 1], "count": 4}])", "vary[0].range"},
      {R"([{"path": "controller.gamma", "range": [1, 3], "count": -4}])", "vary[0].count"},
      {R"([{"path": "controller.gamma", "lognormal": [0, 0]}], "design": "monte_carlo",
          "samples": 5)",
       "vary[0].lognormal"},
      {R"([{"path": "controller.gamma", "uniform": [1, 2]}], "design": "monte_carlo",
          "samples": 1000000)",
       "samples"}};
  for (const auto& [vary, field] : cases) {
    io::Json json = io::Json::parse(R"({"vary": )" + vary + "}");
    json["base"] = testing::small_scenario();
    testing::write_text(dir.path / "bad.json", json.dump());
    const CommandRun r =
        run((dir.path / "bad.json").string() + " --out-dir " + (dir.path / "out").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(field), std::string::npos) << field << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir.path / "out")) << field;
  }
  const CommandRun threads = run((dir.path / "bad.json").string() + " --out-dir " +
                                 (dir.path / "out").string() + " --threads 0");
  EXPECT_EQ(threads.exit_code, 2);
  EXPECT_NE(threads.output.find("--threads"), std::string::npos) << threads.output;
}

TEST(SweepCli, KilledWithSigkillAndResumedGivesTheUninterruptedFiles) {
  testing::ScratchDir dir("sweep_cli_kill");
  const int total = 40;
  const fs::path sweep = write_model_sweep(dir.path, total);
  const fs::path whole = dir.path / "whole", killed = dir.path / "killed";
  ASSERT_EQ(
      run(sweep.string() + " --out-dir " + whole.string() + " --quiet --no-figures").exit_code, 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(YIELDTRACK_CLI, YIELDTRACK_CLI, "sweep", sweep.c_str(), "--out-dir", killed.c_str(),
            "--quiet", "--no-figures", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (journal_rows(killed / "journal.sqlite") < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const long done = journal_rows(killed / "journal.sqlite");
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  EXPECT_GE(done, 3);
  EXPECT_LT(done, total);
  const CommandRun resumed =
      run(sweep.string() + " --out-dir " + killed.string() + " --resume --no-figures");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(done) + " from the journal"), std::string::npos)
      << resumed.output;
  expect_same_outputs(whole, killed);
  // Without --resume an existing journal is not overwritten.
  EXPECT_EQ(run(sweep.string() + " --out-dir " + killed.string()).exit_code, 2);
}

TEST(SweepCli, OneAndTwoThreadsGiveTheSameFiles) {
  testing::ScratchDir dir("sweep_cli_threads");
  const fs::path sweep = write_model_sweep(dir.path, 12);
  const std::string args = sweep.string() + " --quiet --no-figures --out-dir ";
  ASSERT_EQ(run(args + (dir.path / "one").string()).exit_code, 0);
  ASSERT_EQ(run(args + (dir.path / "two").string() + " --threads 2").exit_code, 0);
  expect_same_outputs(dir.path / "one", dir.path / "two");
}

}  // namespace
}  // namespace yieldtrack
