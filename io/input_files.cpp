// The files a run reads and the output-is-an-input check (io/input_files.h).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <nlohmann/json.hpp>

#include <yieldtrack/io/input_files.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack::io {
namespace {

namespace fs = std::filesystem;

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

bool known(const std::vector<fs::path>& files, const fs::path& file) {
  return std::any_of(files.begin(), files.end(),
                     [&](const fs::path& f) { return same_file(f, file); });
}

void collect(const fs::path& file, std::vector<fs::path>& files);

// Every string in `json` that names an existing regular file.
void collect_strings(const nlohmann::json& json, const fs::path& base,
                     std::vector<fs::path>& files) {
  if (json.is_string()) {
    const std::string text = json.get<std::string>();
    if (text.empty() || text.size() > 4096) return;
    fs::path candidate = text;
    if (candidate.is_relative()) candidate = base / candidate;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && !known(files, candidate)) collect(candidate, files);
    return;
  }
  if (json.is_structured()) {
    for (const auto& item : json) collect_strings(item, base, files);
  }
}

void collect(const fs::path& file, std::vector<fs::path>& files) {
  files.push_back(file);
  std::ifstream in(file);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);  // no throw
  if (!json.is_discarded()) collect_strings(json, file.parent_path(), files);
}

}  // namespace

std::vector<fs::path> input_files(const fs::path& file) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) collect(file, files);
  return files;
}

namespace {

void check_output_place(const OutputFile& out) {
  std::error_code ec;
  if (fs::is_directory(out.path, ec)) {
    throw InputError(out.option, out.path.string(), "is a folder; give a file name");
  }
  const fs::path parent = out.path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw InputError(out.option, out.path.string(),
                     "the output folder " + parent.string() + " does not exist");
  }
  const fs::path folder = parent.empty() ? fs::path(".") : parent;
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw InputError(out.option, out.path.string(),
                     "the output folder " + folder.string() + " is not writable: " +
                         std::error_code(errno, std::generic_category()).message());
  }
}

// Two outputs with the same path: the second write would replace the first.
bool same_output(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  const fs::path x = fs::weakly_canonical(fs::absolute(a), ec);
  const fs::path y = fs::weakly_canonical(fs::absolute(b), ec);
  return x == y || same_file(a, b);
}

}  // namespace

void check_outputs(const std::vector<fs::path>& inputs, const std::vector<OutputFile>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputFile& out = outputs[i];
    if (out.path.empty()) continue;
    check_output_place(out);
    for (std::size_t j = 0; j < i; ++j) {
      if (!outputs[j].path.empty() && same_output(outputs[j].path, out.path))
        throw InputError(out.option, out.path.string(),
                         "is also the path of " + outputs[j].option +
                             "; one file would replace the other: give each output its own path");
    }
    for (const fs::path& in : inputs) {
      if (same_file(in, out.path)) {
        throw InputError(out.option, out.path.string(),
                         "is the input file " + in.string() +
                             "; writing it would destroy the input: choose another path");
      }
    }
  }
}

void prepare_output_folder(const std::string& option, const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec)) throw InputError(option, dir.string(), "is a file, not a folder");
  fs::create_directories(dir, ec);
  if (ec) {
    throw InputError(option, dir.string(), "the folder cannot be created: " + ec.message());
  }
}

std::vector<OutputFile> outputs_in(const std::string& option, const fs::path& dir,
                                   const std::vector<std::string>& names) {
  std::vector<OutputFile> out;
  for (const std::string& name : names) out.push_back({option, dir / name});
  return out;
}

}  // namespace yieldtrack::io
