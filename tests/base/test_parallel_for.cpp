// parallel_for: every index runs once, and an exception thrown by any worker (a bad_alloc
// in a worker thread, injected here) reaches the caller instead of std::terminate.
#include <doctest/doctest.h>

#include <atomic>
#include <future>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/base/parallel_for.h"

using namespace manimo;

TEST_CASE("parallel_for runs every index exactly once") {
  std::vector<std::atomic<int>> hits(1000);
  parallel_for(
      1000, [&](int i) { hits[i].fetch_add(1); }, 2);
  int wrong = 0;
  for (const auto& h : hits) wrong += h.load() != 1;
  CHECK(wrong == 0);
}

TEST_CASE("a bad_alloc in a worker thread is rethrown on the calling thread") {
  const std::thread::id caller = std::this_thread::get_id();
  std::promise<void> worker_failed;
  std::shared_future<void> failed = worker_failed.get_future().share();
  std::atomic<bool> thrown_off_caller{false};
  // The calling thread blocks at index 0 until a worker thread is about to throw, so the
  // failure is certainly raised on another thread.
  auto fn = [&](int i) {
    if (std::this_thread::get_id() != caller) {
      if (!thrown_off_caller.exchange(true)) worker_failed.set_value();
      throw std::bad_alloc();
    }
    if (i == 0) failed.wait();
  };
  CHECK_THROWS_AS(parallel_for(100, fn, 2), std::bad_alloc);
  CHECK(thrown_off_caller.load());
}

TEST_CASE("the first worker exception wins and later indices are not started") {
  std::atomic<int> started{0};
  auto fn = [&](int i) {
    started.fetch_add(1);
    if (i == 3) throw std::runtime_error("index 3 failed");
  };
  try {
    parallel_for(100000, fn, 2);
    FAIL("parallel_for returned normally");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "index 3 failed");
  }
  CHECK(started.load() < 100000);
}

TEST_CASE("an exception on the single-thread path propagates too") {
  CHECK_THROWS_AS(parallel_for(
                      10,
                      [](int i) {
                        if (i == 5) throw std::bad_alloc();
                      },
                      1),
                  std::bad_alloc);
}
