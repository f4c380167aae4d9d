// The repository's examples/ folder, for tests that read its files.
#pragma once

#include <filesystem>

namespace yieldtrack::testing {

inline const std::filesystem::path kExamples =
    std::filesystem::path(YIELDTRACK_SOURCE_DIR) / "examples";

}  // namespace yieldtrack::testing
