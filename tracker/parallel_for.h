// Running f(i) for i in [0, n) on a few threads (private to tracker/).
// Thread safety: f must be safe to call from several threads at once.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace yieldtrack {

// `requested` threads (0: the hardware's), at most n and at least 1.
inline int thread_count(int requested, int n) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(requested > 0 ? requested : hardware, n));
}

// f(i) for i in [0, n) on `threads` threads; the first exception is rethrown.
template <class F>
void for_each_index(int n, int threads, F&& f) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex lock;
  auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        f(i);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!failure) failure = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace yieldtrack
