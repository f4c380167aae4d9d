// The rules of SweepOptions: how many threads, and an output folder that
// replaces no input of the sweep.
#include <string>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/sweep.h>

namespace yieldtrack::study {
namespace {

namespace fs = std::filesystem;

// An empty path is the current folder (a file name without a folder lives there).
bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  const auto folder = [&ec](const fs::path& p) {
    return fs::weakly_canonical(fs::absolute(p.empty() ? fs::path(".") : p, ec), ec);
  };
  return folder(a) == folder(b);
}

}  // namespace

void validate(const SweepOptions& options) {
  if (options.threads < 1 || options.threads > 1024)
    throw InputError("threads", std::to_string(options.threads), "must be in [1, 1024]");
  std::error_code ec;
  if (fs::exists(options.out_dir, ec) && !fs::is_directory(options.out_dir, ec))
    throw InputError("out_dir", options.out_dir.string(), "is a file, not a folder");
}

void validate(const SweepOptions& options, const SweepSpec& spec, const fs::path& inputs_dir) {
  validate(options);
  const fs::path& out = options.out_dir;
  if (!inputs_dir.empty() && same_folder(out, inputs_dir))
    throw InputError("out_dir", out.string(),
                     "is the folder of the sweep's inputs; choose a folder of its own");
  if (same_folder(out, spec.base_dir))
    throw InputError("out_dir", out.string(),
                     "is the base scenario's folder; choose a folder of its own");
}

}  // namespace yieldtrack::study
