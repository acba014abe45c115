#pragma once
// Runs body(i) for i in [0, count) on a few threads. Each index must write only its own result, so the
// outcome does not depend on the scheduling; the first exception is rethrown on the calling thread.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace fovx::sim {

inline void parallel_for(int count, unsigned threads, const std::function<void(int)>& body,
                         const std::function<void(int done)>& on_progress = {}) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // More threads than indices do nothing; asked for thousands, the system may refuse them.
  threads = std::min(threads, static_cast<unsigned>(std::max(1, count)));
  std::atomic<int> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
      ++done;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // fewer threads: the same results, later
    }
  }
  std::thread reporter;
  std::atomic<bool> finished{false};
  if (on_progress) {
    reporter = std::thread([&] {
      while (!finished) {
        on_progress(done);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
  }
  work();
  for (auto& t : pool) t.join();
  finished = true;
  if (reporter.joinable()) reporter.join();
  if (on_progress) on_progress(done);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace fovx::sim
