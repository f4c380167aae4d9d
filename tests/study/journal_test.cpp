// The sweep's journal: finished cases committed as a batch are all there when
// the journal is opened again (--resume), with their values and metrics; an
// index written twice keeps its last result (insert or replace).
#include <gtest/gtest.h>

#include "tests/study/sweep_fixtures.h"
#include <yieldtrack/study/journal.h>

namespace yieldtrack::study {
namespace {

CaseResult finished_case(long index, const std::string& status, double metric) {
  CaseResult r;
  r.index = index;
  r.values = {Json(index * 0.5)};
  r.status = status;
  r.metrics = {{"decay_rate", metric}};
  return r;
}

TEST(Journal, ABatchOfCasesIsThereWhenTheJournalIsOpenedAgain) {
  testing::ScratchDir dir("journal_batch");
  const std::filesystem::path file = dir.path / "journal.sqlite";
  {
    Journal journal(file, "identity", false);
    journal.record({finished_case(0, "ok", 1.5), finished_case(2, "input_error", 0),
                    finished_case(0, "ok", 2.5)});
    journal.record(finished_case(7, "numerical_error", 3));
    journal.record(std::vector<CaseResult>{});  // nothing to commit
  }
  Journal again(file, "identity", true);
  const std::map<long, CaseResult> cases = again.finished();
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases.at(0).metrics["decay_rate"], 2.5);  // the later result of case 0
  EXPECT_EQ(cases.at(2).status, "input_error");
  EXPECT_EQ(cases.at(7).values, std::vector<Json>{Json(3.5)});
  EXPECT_THROW(Journal(file, "another sweep", true), InputError);
}

}  // namespace
}  // namespace yieldtrack::study
