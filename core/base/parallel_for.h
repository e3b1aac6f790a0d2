// A minimal work-sharing loop on std::thread: calls fn(i) for every i in [0, count), with the
// indices handed out one at a time to up to `max_threads` workers (default: the machine's
// hardware threads). fn must be safe to run concurrently for
// different i. Used for the blocked Gram matrix and the all-sources Dijkstra.
// An exception from fn on any thread (a bad_alloc in a worker) stops the loop: no new
// indices are started, the threads are joined, and the first exception is rethrown on the
// calling thread, where the caller's error handling turns it into an error. A thread that
// cannot be started only means fewer workers.
#pragma once
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace manimo {

// The machine's hardware threads (1 when the platform cannot tell).
inline int default_thread_count() {
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 256u));
}

template <class Fn>
void parallel_for(int count, Fn&& fn, int max_threads = default_thread_count()) {
  const int threads = std::max(1, std::min(max_threads, count));
  if (threads == 1) {
    for (int i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  std::mutex first_mutex;
  std::exception_ptr first;
  auto worker = [&]() noexcept {
    try {
      for (int i = next.fetch_add(1); i < count && !stop.load(); i = next.fetch_add(1)) fn(i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(first_mutex);
      if (!first) first = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads - 1));
  try {
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  } catch (const std::system_error&) {  // no more threads: the ones running share the work
  }
  worker();
  for (auto& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace manimo
