// validate(SweepOptions): threads in [1, 1024]; an output folder that is a file,
// the sweep's own folder or the base's folder is refused, naming out_dir.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/study/sweep_fixtures.h"
#include <yieldtrack/model/errors.h>
#include <yieldtrack/study/sweep.h>

namespace yieldtrack::study {
namespace {

namespace fs = std::filesystem;

SweepSpec gamma_sweep(const fs::path& base_dir) {
  io::Json json = io::Json::parse(R"({"vary": [{"path": "controller.gamma", "values": [1, 2]}]})");
  json["base"] = testing::small_scenario();
  return parse_sweep_spec(json, base_dir);
}

std::string field_of(const SweepOptions& options, const SweepSpec& spec,
                     const fs::path& inputs = {}) {
  try {
    validate(options, spec, inputs);
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(SweepOptions, ThreadsOutsideOneToThousandTwentyFourAreRefused) {
  const testing::ScratchDir dir("sweep_options_threads");
  const SweepSpec spec = gamma_sweep(dir.path);
  SweepOptions o;
  o.out_dir = dir.path / "out";
  for (int threads : {0, -3, 1025}) {
    o.threads = threads;
    EXPECT_EQ(field_of(o, spec), "threads") << threads;
  }
  for (int threads : {1, 1024}) {
    o.threads = threads;
    EXPECT_EQ(field_of(o, spec), "") << threads;
  }
}

TEST(SweepOptions, AnOutputFolderOverTheInputsIsRefused) {
  const testing::ScratchDir dir("sweep_options_out_dir");
  const SweepSpec spec = gamma_sweep(dir.path / "base");
  fs::create_directories(dir.path / "base");
  std::ofstream(dir.path / "a_file") << "x";
  SweepOptions o;
  o.out_dir = dir.path / "a_file";
  EXPECT_EQ(field_of(o, spec), "out_dir");
  o.out_dir = dir.path / "base" / ".";  // the base's folder, spelt otherwise
  EXPECT_EQ(field_of(o, spec), "out_dir");
  o.out_dir = dir.path / "sweeps";
  EXPECT_EQ(field_of(o, spec, dir.path / "sweeps"), "out_dir");  // the sweep file's folder
  EXPECT_EQ(field_of(o, spec, dir.path), "");
  o.out_dir = dir.path / "new" / "folder";  // missing: created by run_sweep
  EXPECT_EQ(field_of(o, spec, dir.path), "");
}

// A base named by a bare file name lives in the current folder: its folder is
// the empty path, which is the current folder, not an error.
TEST(SweepOptions, ABaseInTheCurrentFolderIsTheCurrentFolder) {
  const SweepSpec spec = gamma_sweep("");
  SweepOptions o;
  o.out_dir = "sweep_options_out";
  EXPECT_EQ(field_of(o, spec), "");
  o.out_dir = fs::current_path();
  EXPECT_EQ(field_of(o, spec), "out_dir");
}

}  // namespace
}  // namespace yieldtrack::study
