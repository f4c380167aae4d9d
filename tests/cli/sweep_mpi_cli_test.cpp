// `yieldtrack sweep` under mpirun: two ranks (one or two threads each) write
// exactly the files of a threaded run; --resume over two ranks redoes only
// the cases missing from the journal and ends with the same files; a run
// that fails on rank 0 ends every rank with rank 0's error (no rank waits
// forever: ctest gives these tests a timeout). Without MPI, a build started
// as one of several ranks refuses to run instead of running the sweep twice.
// Started without a launcher, a sweep loads no MPI library (MPI lives in the
// plugin libyieldtrack_mpi.so, opened only under a launcher).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "tests/cli/sweep_cli_util.h"

namespace yieldtrack {
namespace {

namespace fs = std::filesystem;
using testing::CommandRun;
using testing::expect_same_outputs;

CommandRun run_ranks(int ranks, const std::string& arguments) {
  return testing::run_sweep_command(arguments, std::string(YIELDTRACK_MPIEXEC) +
                                                   " --allow-run-as-root --oversubscribe -np " +
                                                   std::to_string(ranks) + " ");
}

void delete_journal_rows(const fs::path& journal, const std::string& where) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(journal.c_str(), &db), SQLITE_OK);
  const std::string sql = "delete from cases where " + where;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  EXPECT_GT(sqlite3_changes(db), 0);
  sqlite3_close(db);
}

std::string sweep_args(const fs::path& sweep, const fs::path& out) {
  return sweep.string() + " --quiet --no-figures --out-dir " + out.string();
}

TEST(SweepMpi, TwoRanksWriteTheThreadedFilesAndResumeTheSame) {
  if (!YIELDTRACK_HAVE_MPI) GTEST_SKIP() << "built without MPI";
  testing::ScratchDir dir("sweep_mpi");
  const fs::path sweep = testing::write_model_sweep(dir.path, 12);
  const fs::path threads = dir.path / "threads", ranks = dir.path / "ranks";
  ASSERT_EQ(testing::run_sweep_command(sweep_args(sweep, threads) + " --threads 2").exit_code, 0);
  // Two ranks of two threads each.
  const CommandRun mpi = run_ranks(2, sweep_args(sweep, ranks) + " --threads 2");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  EXPECT_NE(mpi.output.find("12 cases (12 run, 0 from the journal) in "), std::string::npos)
      << mpi.output;
  EXPECT_NE(mpi.output.find(" on 2 thread(s) x 2 rank(s)"), std::string::npos) << mpi.output;
  expect_same_outputs(threads, ranks);
  // The same folder with cases 1, 4, 7, 10 and the outputs gone, resumed
  // over two ranks of one thread.
  for (const char* file : {"cases.csv", "summary.json", "summary.md"}) fs::remove(ranks / file);
  delete_journal_rows(ranks / "journal.sqlite", "\"case\" % 3 = 1");
  const CommandRun resumed = run_ranks(2, sweep_args(sweep, ranks) + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("12 cases (4 run, 8 from the journal) in "), std::string::npos)
      << resumed.output;
  EXPECT_NE(resumed.output.find(" on 1 thread(s) x 2 rank(s)"), std::string::npos)
      << resumed.output;
  expect_same_outputs(threads, ranks);
}

TEST(SweepMpi, AnErrorOnRankZeroEndsEveryRank) {
  if (!YIELDTRACK_HAVE_MPI) GTEST_SKIP() << "built without MPI";
  testing::ScratchDir dir("sweep_mpi_error");
  const fs::path sweep = testing::write_model_sweep(dir.path, 12);
  // The folder holds a journal and --resume is missing: rank 0 refuses while
  // rank 1 asks for cases.
  fs::create_directories(dir.path / "out");
  testing::write_text(dir.path / "out" / "journal.sqlite", "");
  const CommandRun mpi = run_ranks(2, sweep_args(sweep, dir.path / "out"));
  EXPECT_EQ(mpi.exit_code, 2) << mpi.output;
  EXPECT_NE(mpi.output.find("yieldtrack: error: --out-dir"), std::string::npos) << mpi.output;
  EXPECT_EQ(testing::read_text(dir.path / "out" / "journal.sqlite"), "");
}

TEST(SweepWithoutMpi, StartedAsOneOfSeveralRanksRefusesToRun) {
  if (YIELDTRACK_HAVE_MPI) GTEST_SKIP() << "built with MPI (SweepMpi runs the ranks)";
  testing::ScratchDir dir("sweep_no_mpi");
  const fs::path sweep = testing::write_model_sweep(dir.path, 2);
  // What mpirun (Open MPI) tells each of the processes it starts.
  const CommandRun r = testing::run_sweep_command(
      sweep.string() + " --quiet --out-dir " + (dir.path / "out").string(),
      "OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=1 ");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("mpirun = 2 processes: this yieldtrack is built without MPI"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path / "out"));
}

TEST(SweepWithoutLauncher, LoadsNoMpiLibrary) {
  testing::ScratchDir dir("sweep_no_launcher");
  const fs::path sweep = testing::write_model_sweep(dir.path, 2);
  // The dynamic loader lists every file it opens (needed or dlopen'ed).
  const CommandRun r =
      testing::run_sweep_command(sweep_args(sweep, dir.path / "out"), "LD_DEBUG=files ");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("file=libsqlite3.so"), std::string::npos) << "no loader trace";
  EXPECT_EQ(r.output.find("libmpi.so"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("libyieldtrack_mpi.so"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir.path / "out" / "cases.csv"));
}

}  // namespace
}  // namespace yieldtrack
