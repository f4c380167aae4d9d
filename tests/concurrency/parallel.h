// Runs `count` independent jobs on `threads` threads (job i on thread
// i % threads) and collects their results in job order, so that a test can
// compare a parallel run with the serial one element by element.
#pragma once

#include <functional>
#include <thread>
#include <vector>

namespace yieldtrack::testing {

template <typename Result>
std::vector<Result> run_in_parallel(int threads, int count, const std::function<Result(int)>& job) {
  std::vector<Result> results(static_cast<std::size_t>(count));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int i = t; i < count; i += threads) results[static_cast<std::size_t>(i)] = job(i);
    });
  for (std::thread& thread : pool) thread.join();
  return results;
}

template <typename Result>
std::vector<Result> run_serially(int count, const std::function<Result(int)>& job) {
  std::vector<Result> results;
  for (int i = 0; i < count; ++i) results.push_back(job(i));
  return results;
}

}  // namespace yieldtrack::testing
