// The boundary between the study library and the module
// libyieldtrack_sqlite.so (study/sqlite_module.cpp, the only code linked with
// SQLite). The module is opened with dlopen the first time a sweep opens its
// journal (study/journal.cpp), so that every other command starts without
// SQLite (about 1.3 M instructions of relocations at each process start).
//
// The table holds SQLite's own C functions, with their own signatures
// (<sqlite3.h> gives the types and constants; nothing else crosses).
//
// study/journal.cpp opens the module with module_table() (model/module_loader.h:
// NumericalError, exit code 1, when it is missing).
//
// Thread safety: the table is immutable. The functions are SQLite's
// (serialized mode in Debian's build).
#pragma once

#include <sqlite3.h>

extern "C" {

struct YieldtrackSqliteFunctions {
  decltype(&sqlite3_open) open;
  decltype(&sqlite3_close) close;
  decltype(&sqlite3_errmsg) errmsg;
  decltype(&sqlite3_busy_timeout) busy_timeout;
  decltype(&sqlite3_exec) exec;
  decltype(&sqlite3_free) free;
  decltype(&sqlite3_prepare_v2) prepare_v2;
  decltype(&sqlite3_finalize) finalize;
  decltype(&sqlite3_bind_text) bind_text;
  decltype(&sqlite3_bind_int64) bind_int64;
  decltype(&sqlite3_step) step;
  decltype(&sqlite3_column_text) column_text;
  decltype(&sqlite3_column_int64) column_int64;
};

}  // extern "C"
