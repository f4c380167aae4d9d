// The journal of a sweep: a SQLite database (journal.sqlite in the output
// folder) with one row per finished case, committed as the writer receives
// the finished cases (one transaction for the cases it receives at once,
// write-ahead log), so that a sweep killed at any moment (SIGINT, SIGTERM,
// kill -9) loses at most the cases that were running or not yet committed,
// and --resume redoes only those. Users may query a running sweep:
//   sqlite3 DIR/journal.sqlite "select status, count(*) from cases group by status"
// Tables: meta(key, value) holds the sweep's identity (its canonical JSON);
// cases("case", status, message, "values", metrics) holds JSON text for the
// values and metrics.
//
// Thread safety: not thread-safe: one Journal, used by one thread (the sweep's
// writer); other processes may read the database at any time.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <yieldtrack/study/case_runner.h>

struct sqlite3;

namespace yieldtrack::study {

class Journal {
 public:
  // Opens DIR/journal.sqlite. A journal of another sweep (different
  // `identity`) is an InputError naming --resume; an existing journal
  // without `resume` is an InputError too (nothing is overwritten).
  Journal(const std::filesystem::path& file, const std::string& identity, bool resume);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // The cases finished in earlier runs, by index.
  std::map<long, CaseResult> finished() const;
  // Commits one finished case (its own transaction).
  void record(const CaseResult& result);
  // Commits finished cases in one transaction (all or none of them).
  void record(const std::vector<CaseResult>& results);

 private:
  void execute(const std::string& sql) const;
  sqlite3* db_ = nullptr;
};

}  // namespace yieldtrack::study
