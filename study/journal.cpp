// The SQLite journal of a sweep (Debian's shared SQLite, linked).
#include <sqlite3.h>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/journal.h>

namespace yieldtrack::study {

namespace {

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK)
      throw NumericalError(std::string("journal: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  void bind(int i, const std::string& text) {
    sqlite3_bind_text(statement_, i, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  }
  void bind(int i, long value) { sqlite3_bind_int64(statement_, i, value); }
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw NumericalError(std::string("journal: ") + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(statement_, column);
    return p ? reinterpret_cast<const char*>(p) : "";
  }
  void reset() { sqlite3_reset(statement_); }
  long integer(int column) const {
    return static_cast<long>(sqlite3_column_int64(statement_, column));
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

std::string stored_identity(sqlite3* db) {
  Statement s(db, "select value from meta where key = 'sweep'");
  return s.step() ? s.text(0) : "";
}

}  // namespace

Journal::Journal(const std::filesystem::path& file, const std::string& identity, bool resume) {
  const bool existed = std::filesystem::exists(file);
  if (existed && !resume)
    throw InputError("--out-dir", file.parent_path().string(),
                     "holds the journal of a sweep (journal.sqlite): pass --resume to continue "
                     "it, or choose another folder");
  if (sqlite3_open(file.string().c_str(), &db_) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("--out-dir", file.string(), "cannot open the journal: " + message);
  }
  sqlite3_busy_timeout(db_, 10000);
  execute("pragma journal_mode = wal");
  execute("pragma synchronous = normal");
  execute("create table if not exists meta (key text primary key, value text)");
  execute(
      "create table if not exists cases (\"case\" integer primary key, status text, "
      "message text, \"values\" text, metrics text)");
  const std::string stored = stored_identity(db_);
  if (stored.empty()) {
    Statement s(db_, "insert into meta (key, value) values ('sweep', ?)");
    s.bind(1, identity);
    s.step();
  } else if (stored != identity) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("--resume", file.string(),
                     "the journal was written by a different sweep (spec or base changed); "
                     "use another --out-dir");
  }
}

Journal::~Journal() {
  if (db_) sqlite3_close(db_);
}

void Journal::execute(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw NumericalError("journal: " + message);
  }
}

std::map<long, CaseResult> Journal::finished() const {
  std::map<long, CaseResult> cases;
  Statement s(db_, "select \"case\", status, message, \"values\", metrics from cases");
  while (s.step()) {
    CaseResult r;
    r.index = s.integer(0);
    r.status = s.text(1);
    r.message = s.text(2);
    for (const Json& v : Json::parse(s.text(3))) r.values.push_back(v);
    r.metrics = Json::parse(s.text(4));
    cases.emplace(r.index, std::move(r));
  }
  return cases;
}

void Journal::record(const CaseResult& result) { record(std::vector<CaseResult>{result}); }

void Journal::record(const std::vector<CaseResult>& results) {
  if (results.empty()) return;
  execute("begin");
  try {
    Statement s(db_,
                "insert or replace into cases (\"case\", status, message, \"values\", metrics) "
                "values (?, ?, ?, ?, ?)");
    for (const CaseResult& result : results) {
      s.bind(1, result.index);
      s.bind(2, result.status);
      s.bind(3, result.message);
      s.bind(4, Json(result.values).dump());
      s.bind(5, result.metrics.dump());
      s.step();
      s.reset();
    }
  } catch (...) {
    sqlite3_exec(db_, "rollback", nullptr, nullptr, nullptr);
    throw;
  }
  execute("commit");
}

}  // namespace yieldtrack::study
