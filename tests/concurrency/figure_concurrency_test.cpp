// Figures written on 4 threads at once are byte for byte the figure written
// alone (PLplot's process-wide current stream mixed concurrent figures).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tests/concurrency/parallel.h"
#include <yieldtrack/report/plot.h>

namespace yieldtrack::report {
namespace {

namespace fs = std::filesystem;
constexpr int kFigureThreads = 4;

Figure figure(int i) {
  Series s;
  s.label = "series " + std::to_string(i);
  for (int j = 0; j <= 100; ++j) {
    s.x.push_back(0.1 * j);
    s.y.push_back(2.0 + std::sin(0.1 * j + i));
  }
  Panel panel;
  panel.title = "figure " + std::to_string(i);
  panel.series = {s};
  Figure f;
  f.panels = {panel, panel};
  return f;
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FigureConcurrency, FourThreadsWriteTheSameBytesAsOne) {
  const fs::path dir =
      fs::temp_directory_path() / ("yieldtrack_figures_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int count = 2 * kFigureThreads;
  const std::function<std::string(int)> serial_job = [&](int i) {
    const fs::path file = dir / ("serial_" + std::to_string(i) + ".svg");
    write_svg(figure(i), file);
    return read_file(file);
  };
  const std::function<std::string(int)> parallel_job = [&](int i) {
    const fs::path file = dir / ("parallel_" + std::to_string(i) + ".svg");
    write_svg(figure(i), file);
    return read_file(file);
  };
  const auto serial = testing::run_serially(count, serial_job);
  const auto parallel = testing::run_in_parallel(kFigureThreads, count, parallel_job);
  for (int i = 0; i < count; ++i) {
    ASSERT_NE(serial[i].find("<svg"), std::string::npos) << i;
    EXPECT_EQ(parallel[i], serial[i]) << i;
  }
  EXPECT_NE(serial[0], serial[1]);  // the figures differ, so equality is not vacuous
  fs::remove_all(dir);
}

}  // namespace
}  // namespace yieldtrack::report
