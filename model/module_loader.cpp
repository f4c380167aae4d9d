#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/module_loader.h>

namespace yieldtrack {
namespace {

namespace fs = std::filesystem;

// The directory of the object (program or shared library) holding this code.
fs::path own_directory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&own_directory), &info) == 0 || info.dli_fname == nullptr)
    return {};
  std::error_code error;
  fs::path file = fs::canonical(fs::path(info.dli_fname), error);
  return error ? fs::path(info.dli_fname).parent_path() : file.parent_path();
}

std::vector<fs::path> search_directories() {
  std::vector<fs::path> directories;
  if (const char* dir = std::getenv("YIELDTRACK_MODULE_DIR"); dir != nullptr && *dir != '\0')
    directories.emplace_back(dir);
  if (fs::path own = own_directory(); !own.empty()) {
    directories.push_back(own);
    directories.push_back(own / YIELDTRACK_MODULE_RELATIVE_DIR);
  }
  directories.emplace_back(YIELDTRACK_MODULE_INSTALL_DIR);
  directories.emplace_back(YIELDTRACK_MODULE_BUILD_DIR);
  return directories;
}

}  // namespace

void* module_symbol(const std::string& module, const std::string& symbol) {
  const std::string file = "lib" + module + ".so";
  std::string tried;
  for (const fs::path& directory : search_directories()) {
    const fs::path candidate = directory / file;
    std::error_code error;
    if (!fs::exists(candidate, error)) {
      tried += "\n  " + candidate.string() + ": not found";
      continue;
    }
    // RTLD_LAZY: a function of the module's libraries is bound at its first
    // call, so loading does not resolve the thousands that are never called
    // (Ipopt, MUMPS, BLAS, LAPACK, gfortran: 13.8 M instructions with RTLD_NOW).
    // The modules are linked with --no-undefined: every symbol they use exists.
    void* handle = dlopen(candidate.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += "\n  " + candidate.string() + ": " + dlerror();
      continue;
    }
    if (void* address = dlsym(handle, symbol.c_str())) return address;
    tried += "\n  " + candidate.string() + ": no symbol " + symbol;
  }
  throw NumericalError(
      "cannot load the yieldtrack module " + file +
      " (set YIELDTRACK_MODULE_DIR to the directory that holds it); tried:" + tried);
}

void* library_symbol(const std::string& soname, const std::string& symbol) {
  // Never closed: the functions stay valid for the life of the process.
  void* handle = dlopen(soname.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (handle == nullptr)
    throw NumericalError("cannot load the library " + soname + ": " + dlerror());
  if (void* address = dlsym(handle, symbol.c_str())) return address;
  throw NumericalError("the library " + soname + " has no function " + symbol);
}

}  // namespace yieldtrack
