// Optional modules loaded at first use.
//
// The parts of yieldtrack whose third-party libraries are expensive to load at
// process start (Ipopt with MUMPS, BLAS and LAPACK for planning; PLplot with
// its drivers for figures) are built as separate shared modules,
// lib<module>.so, and opened with dlopen the first time they are needed, so a
// command that neither plans nor plots starts without them.
//
// module_symbol() looks for lib<module>.so in, in this order:
//   1. the directory named by the environment variable YIELDTRACK_MODULE_DIR;
//   2. the directory of the program or shared object that holds this code;
//   3. the installed module directory relative to that one (bin/../lib/yieldtrack);
//   4. the module directory of the installation prefix;
//   5. the build tree the library was built in.
// NumericalError (exit code 1) names every file tried and the loader's message.
//
// Thread safety: may be called concurrently (dlopen and dlsym are thread-safe;
// modules are never unloaded, so returned symbols stay valid).
#pragma once

#include <string>

namespace yieldtrack {

void* module_symbol(const std::string& module, const std::string& symbol);

// A function of a system library opened by its soname (the loader's own
// search: LD_LIBRARY_PATH, the cache, the default directories), the first time
// one is asked for: NLopt, which only the certificate and gain tuning use
// (tracker/nlopt_library.cpp). NumericalError names the library and symbol.
void* library_symbol(const std::string& soname, const std::string& symbol);

// The table of functions a module hands out through `const Table* symbol()`
// (the MPI and SQLite modules), called once per call of module_table.
template <class Table>
const Table& module_table(const std::string& module, const std::string& symbol) {
  using Entry = const Table* (*)();
  return *reinterpret_cast<Entry>(module_symbol(module, symbol))();
}

}  // namespace yieldtrack
