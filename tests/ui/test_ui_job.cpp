// The background job: its result, a blocking wait, cancel, and exceptions as errors.
#include <doctest/doctest.h>

#include <future>
#include <new>
#include <stdexcept>

#include "ui/engine/job.h"

using namespace manimo;
using namespace manimo::ui;

TEST_CASE("a job's result is taken once, after a blocking wait") {
  Job<int> job;
  job_start<int>(job, [](JobControl& c) -> Result<int> {
    c.progress = 0.5;
    job_set_stage(c, "halfway");
    return 41 + 1;
  });
  job_wait(job);
  CHECK_FALSE(job_running(job));
  CHECK(job.progress.load() == 0.5);
  CHECK(job_stage(job) == "halfway");
  std::optional<Result<int>> r = job_take_result(job);
  REQUIRE(r);
  REQUIRE(r->ok());
  CHECK(r->value() == 42);
  CHECK_FALSE(job_take_result(job));  // once
}

TEST_CASE("a cancelled job stops early with what its work returns") {
  Job<int> job;
  std::promise<void> started_promise;
  std::future<void> started = started_promise.get_future();
  job_start<int>(job, [&started_promise](JobControl& c) -> Result<int> {
    started_promise.set_value();
    while (!c.cancel) std::this_thread::yield();  // stands for work that checks the flag
    return Error{"cancelled"};
  });
  started.wait();
  CHECK(job_running(job));
  CHECK_FALSE(job_take_result(job));  // not finished: nothing to take
  job_cancel(job);
  job_wait(job);
  std::optional<Result<int>> r = job_take_result(job);
  REQUIRE(r);
  CHECK(r->error() == "cancelled");
}

TEST_CASE("every exception inside a job becomes its error") {
  Job<int> job;
  job_start<int>(job, [](JobControl&) -> Result<int> { throw std::bad_alloc(); });
  job_wait(job);
  CHECK(job_take_result(job)->error() == "std::bad_alloc");
  job_start<int>(job, [](JobControl&) -> Result<int> { throw std::runtime_error("disk full"); });
  job_wait(job);
  CHECK(job_take_result(job)->error() == "disk full");
  job_start<int>(job, [](JobControl&) -> Result<int> { throw 7; });
  job_wait(job);
  CHECK(job_take_result(job)->error() == "unknown exception");
}

TEST_CASE("destroying a running job cancels and joins it") {
  std::atomic<bool> saw_cancel{false};
  {
    Job<int> job;
    std::promise<void> started_promise;
    std::future<void> started = started_promise.get_future();
    job_start<int>(job, [&](JobControl& c) -> Result<int> {
      started_promise.set_value();
      while (!c.cancel) std::this_thread::yield();
      saw_cancel = true;
      return 0;
    });
    started.wait();
  }
  CHECK(saw_cancel);
}
