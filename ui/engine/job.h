// One piece of background work on its own thread: the UI polls its progress, can cancel it,
// and takes the result once it is done; tests wait for it (job_wait). Every exception the
// work throws becomes the job's error, so none escapes the thread (which would call
// std::terminate and take the editor down). Destroying a job cancels it and joins it.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "core/base/result.h"

namespace manimo::ui {

// What the work sees of its job: the cancel flag to honour and the progress to report.
struct JobControl {
  std::atomic<bool> cancel{false};
  std::atomic<bool> finished{false};
  std::atomic<double> progress{0};  // 0 .. 1
  std::mutex mutex;                 // guards stage (and the job's result)
  std::string stage;
};

void job_set_stage(JobControl& control, const std::string& stage);
std::string job_stage(JobControl& control);
// Lowers the calling thread's scheduling priority where the platform allows it (a no-op
// elsewhere), so long work leaves the UI thread's frames smooth on a busy machine.
void lower_current_thread_priority();

template <class T>
struct Job : JobControl {
  std::thread worker;
  std::optional<Result<T>> result;  // set by the worker as it finishes
  double elapsed_s = 0;             // the work's wall time, set by the worker

  Job() = default;
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;
  ~Job() {
    cancel = true;
    if (worker.joinable()) worker.join();
  }
};

// Runs `work(job)` on a new thread. A previous run must have finished (it is joined).
template <class T>
void job_start(Job<T>& job, std::function<Result<T>(JobControl&)> work) {
  if (job.worker.joinable()) job.worker.join();
  job.cancel = false;
  job.finished = false;
  job.progress = 0;
  job.result.reset();
  job_set_stage(job, "starting");
  job.worker = std::thread([&job, work = std::move(work)] {
    const auto start = std::chrono::steady_clock::now();
    std::optional<Result<T>> result;
    try {
      result = work(job);
    } catch (const std::exception& e) {
      result = Result<T>(Error{e.what()});
    } catch (...) {
      result = Result<T>(Error{"unknown exception"});
    }
    {
      std::lock_guard<std::mutex> lock(job.mutex);
      job.result = std::move(result);
      job.elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    job.finished = true;
  });
}

template <class T>
bool job_running(const Job<T>& job) {
  return job.worker.joinable() && !job.finished;
}

// Asks the work to stop early; it still finishes (with whatever it returns).
inline void job_cancel(JobControl& job) { job.cancel = true; }

// When the work has finished: joins it and returns its result (once); otherwise nullopt.
template <class T>
std::optional<Result<T>> job_take_result(Job<T>& job) {
  if (!job.finished) return std::nullopt;
  if (job.worker.joinable()) job.worker.join();
  std::lock_guard<std::mutex> lock(job.mutex);
  std::optional<Result<T>> out = std::move(job.result);
  job.result.reset();
  return out;
}

// Blocks until the work has finished (for tests and shutdown); the result stays to be taken.
template <class T>
void job_wait(Job<T>& job) {
  if (job.worker.joinable()) job.worker.join();
}

}  // namespace manimo::ui
