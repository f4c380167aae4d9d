// The files a run reads, and the check that no output overwrites one of them.
//
// input_files(f) is f and every file that f's JSON names (a string value that
// is the path of an existing file relative to f's folder, or absolute),
// followed recursively through the JSON files it finds: the model of a
// scenario, the plan of a pipeline, the model of that plan, reference files...
// check_outputs compares by file identity (std::filesystem::equivalent), so
// "plan.json", "./plan.json" and a hard link are all the same file.
// Free functions without state: safe to call from any thread.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace yieldtrack::io {

std::vector<std::filesystem::path> input_files(const std::filesystem::path& file);

// One output of a command: the option that names it and its path.
struct OutputFile {
  std::string option;  // "--output", "--out-dir", ...
  std::filesystem::path path;
};

// Throws InputError(option, path, rule) when an output is one of `inputs`,
// is the path of another output, is a folder, or lies in a folder that does
// not exist or is not writable. Run it before anything is computed or written.
void check_outputs(const std::vector<std::filesystem::path>& inputs,
                   const std::vector<OutputFile>& outputs);

// An output folder (--plots DIR, --out-dir DIR): created if missing; an
// InputError(option, dir, rule) if it is a file or cannot be created.
void prepare_output_folder(const std::string& option, const std::filesystem::path& dir);

// The files `dir`/name for each name (the fixed outputs of a folder).
std::vector<OutputFile> outputs_in(const std::string& option, const std::filesystem::path& dir,
                                   const std::vector<std::string>& names);

}  // namespace yieldtrack::io
