// JSON paths into a sweep's base: keys joined by '.', array elements as [i]
// ("plant_model.constants.k0", "controller.observer_gains[0]").
//
// Thread safety: pure functions of their arguments; safe to call from any thread.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include <yieldtrack/io/json_util.h>

namespace yieldtrack::study {

using PathStep = std::variant<std::string, std::size_t>;  // object key or array index

// InputError(field, path, ...) for an empty path, an empty key or a bad index.
std::vector<PathStep> parse_json_path(const std::string& path, const std::string& field);

// The value at `path`, or nullptr when a step does not exist.
const io::Json* find_at(const io::Json& json, const std::vector<PathStep>& steps);

// Sets the value at `path`. Every step but the last must exist; the last may
// be a new key of an existing object. InputError(field, path, ...) otherwise.
void set_at(io::Json& json, const std::vector<PathStep>& steps, io::Json value,
            const std::string& path, const std::string& field);

// Replaces a string met along `path` (before its last step) that names a
// JSON file (relative to `base_dir`) by the file's content, so that a path
// can go into a model given by file name.
void inline_files_along(io::Json& json, const std::vector<PathStep>& steps,
                        const std::filesystem::path& base_dir);

}  // namespace yieldtrack::study
