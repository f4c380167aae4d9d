// The module libyieldtrack_sqlite.so: SQLite's functions behind the table of
// study/sqlite_module.h, which study/journal.cpp opens when a sweep opens its
// journal.
#include "study/sqlite_module.h"

namespace {

const YieldtrackSqliteFunctions kFunctions{
    &sqlite3_open,        &sqlite3_close,      &sqlite3_errmsg,     &sqlite3_busy_timeout,
    &sqlite3_exec,        &sqlite3_free,       &sqlite3_prepare_v2, &sqlite3_finalize,
    &sqlite3_bind_text,   &sqlite3_bind_int64, &sqlite3_step,       &sqlite3_column_text,
    &sqlite3_column_int64};

}  // namespace

extern "C" __attribute__((visibility("default"))) const YieldtrackSqliteFunctions*
yieldtrack_sqlite_functions() {
  return &kFunctions;
}
