// A minimal parallel loop for independent per-pose work (operators, harmonic fields, Reeb graphs).
// Hand-written: the dependencies offer no plain thread pool (Ceres' is internal; TBB/OpenMP are not in the
// dependency list). The first exception thrown by any iteration is rethrown on the calling thread after all
// workers stop; iterations must not call a Reporter (its callbacks are not required to be thread-safe).
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hskel {

// Runs f(i) for i in [0, n) on up to `threads` threads (0 = the hardware concurrency).
template <typename F>
void parallel_for(int n, int threads, F&& f) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, n);
  if (threads <= 1) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex m;
  auto work = [&] {
    for (int i = next++; i < n; i = next++) {
      {
        std::lock_guard<std::mutex> lock(m);
        if (error) return;
      }
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace hskel
