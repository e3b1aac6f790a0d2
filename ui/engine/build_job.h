// A space build on a worker thread: the UI polls progress, can cancel, and picks up the
// result when it is done. The engine's build hook runs on the worker and touches nothing
// but its own inputs and this job's guarded fields.
#pragma once
#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "ui/model/engine.h"

namespace manimo::ui {

struct BuildJob {
  std::thread worker;
  std::atomic<bool> cancel{false};
  std::atomic<bool> finished{false};
  std::atomic<double> progress{0};
  std::mutex mutex;  // guards stage and result
  std::string stage;
  std::optional<Result<SpaceView>> result;
  double elapsed_s = 0;  // set by the worker when it finishes
  BuildRequest request;

  BuildJob() = default;
  BuildJob(const BuildJob&) = delete;
  BuildJob& operator=(const BuildJob&) = delete;
  ~BuildJob();  // cancels and joins
};

// Starts `engine.build_space(request)` on a new thread. The job must not be running.
void build_job_start(BuildJob& job, const Engine& engine, BuildRequest request);
// When the worker has finished: joins it and returns its result (once); otherwise nullopt.
std::optional<Result<SpaceView>> build_job_take_result(BuildJob& job);
bool build_job_running(const BuildJob& job);
std::string build_job_stage(BuildJob& job);

}  // namespace manimo::ui
