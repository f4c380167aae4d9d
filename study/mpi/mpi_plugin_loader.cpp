// mpi_plugin() for the study library: opens the MPI plugin
// libyieldtrack_mpi.so at the first call (study/mpi/mpi_plugin.h says where
// it is looked for), so that a process loads MPI's libraries only when an MPI
// launcher started it. The plugin is never closed: its functions stay valid
// for the life of the process.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "study/mpi/mpi_plugin.h"
#include <yieldtrack/model/errors.h>

namespace yieldtrack::study {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginFile = "libyieldtrack_mpi.so";

// The directory of the program or shared object holding this code.
fs::path own_directory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&own_directory), &info) == 0 || info.dli_fname == nullptr)
    return {};
  std::error_code error;
  const fs::path file = fs::canonical(fs::path(info.dli_fname), error);
  return error ? fs::path(info.dli_fname).parent_path() : file.parent_path();
}

std::vector<fs::path> plugin_candidates() {
  if (const char* file = std::getenv("YIELDTRACK_MPI_PLUGIN"); file != nullptr && *file != '\0')
    return {fs::path(file)};
  std::vector<fs::path> files;
  if (const fs::path own = own_directory(); !own.empty()) {
    files.push_back(own / kPluginFile);
    files.push_back(own / YIELDTRACK_MPI_PLUGIN_RELATIVE_DIR / kPluginFile);
  }
  files.push_back(fs::path(YIELDTRACK_MPI_PLUGIN_INSTALL_DIR) / kPluginFile);
  return files;
}

// The plugin's table from `file`, or null with the reason appended to `tried`.
const YieldtrackMpiFunctions* open_plugin(const fs::path& file, std::string& tried) {
  std::error_code error;
  if (!fs::exists(file, error)) {
    tried += "\n  " + file.string() + ": not found";
    return nullptr;
  }
  void* handle = dlopen(file.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (handle == nullptr) {
    tried += "\n  " + file.string() + ": " + dlerror();
    return nullptr;
  }
  using Entry = const YieldtrackMpiFunctions* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "yieldtrack_mpi_functions"));
  const YieldtrackMpiFunctions* functions = entry != nullptr ? entry() : nullptr;
  if (functions == nullptr || functions->version != YIELDTRACK_MPI_PLUGIN_VERSION) {
    tried += "\n  " + file.string() + ": not a yieldtrack MPI plugin of this version";
    return nullptr;
  }
  return functions;
}

const YieldtrackMpiFunctions& load_plugin() {
  std::string tried;
  for (const fs::path& file : plugin_candidates())
    if (const YieldtrackMpiFunctions* functions = open_plugin(file, tried)) return *functions;
  throw NumericalError(std::string("cannot open the MPI plugin ") + kPluginFile +
                       ", which a process started by an MPI launcher needs (install yieldtrack "
                       "where every node sees it, or set YIELDTRACK_MPI_PLUGIN to the file); "
                       "tried:" +
                       tried);
}

}  // namespace

const YieldtrackMpiFunctions& mpi_plugin() {
  static const YieldtrackMpiFunctions& functions = load_plugin();
  return functions;
}

}  // namespace yieldtrack::study
