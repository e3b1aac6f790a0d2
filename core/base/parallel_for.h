// A minimal work-sharing loop on std::thread: calls fn(i) for every i in [0, count), with the
// indices handed out one at a time to up to `max_threads` workers (default: the hardware's
// threads, at most 2, the machine this targets). fn must be safe to run concurrently for
// different i. Used for the blocked Gram matrix and the all-sources Dijkstra.
#pragma once
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace manimo {

inline int default_thread_count() {
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 2u));
}

template <class Fn>
void parallel_for(int count, Fn&& fn, int max_threads = default_thread_count()) {
  const int threads = std::max(1, std::min(max_threads, count));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) fn(i);
  };
  if (threads == 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace manimo
