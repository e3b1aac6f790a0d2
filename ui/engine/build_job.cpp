#include "ui/engine/build_job.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

namespace manimo::ui {

BuildJob::~BuildJob() {
  cancel = true;
  if (worker.joinable()) worker.join();
}

void build_job_start(BuildJob& job, const Engine& engine, BuildRequest request) {
  // A finished worker that nobody polled is still joinable: join it before reassigning, or
  // std::thread's move assignment would call std::terminate.
  if (job.worker.joinable()) job.worker.join();
  job.cancel = false;
  job.finished = false;
  job.progress = 0;
  job.result.reset();
  job.stage = "starting";
  job.request = request;
  // The worker gets copies of the hook and the request: nothing it reads changes under it.
  auto build = engine.build_space;
  auto open = engine.open_space;
  auto save = engine.save_space;
  job.worker = std::thread([&job, build, open, save, request = std::move(request)] {
    // A lower priority for a build keeps the UI thread's frames smooth on a busy machine
    // (Linux applies setpriority to one thread when given its thread id). Opening a space
    // file is short (a few hundred ms): it keeps normal priority, so a loaded machine does
    // not starve the start-up spaces.
    if (request.open_path.empty())
      setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 5);
    const auto start = std::chrono::steady_clock::now();
    auto seconds_since_start = [start] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    std::optional<Result<SpaceView>> result;
    double elapsed = -1;  // the build's time, without the cache write
    // Any exception (open, build, save, bad_alloc) becomes the job's error: one escaping a
    // thread would call std::terminate and take the editor down.
    try {
      if (!request.open_path.empty() && open) {
        {
          std::lock_guard<std::mutex> lock(job.mutex);
          job.stage = "opening " + request.open_path;
        }
        result = open(request.open_path);
      } else if (!build) {
        result = Result<SpaceView>(Error{"building is not available in this build of the editor"});
      } else {
        auto progress = [&job](double fraction, const std::string& stage) {
          job.progress = fraction;
          std::lock_guard<std::mutex> lock(job.mutex);
          job.stage = stage;
        };
        result = build(request, progress, job.cancel);
      }
      elapsed = seconds_since_start();
      // Caching a fresh build is the worker's job too: the write (and its fsync) stays off
      // the UI thread.
      if (request.open_path.empty() && !request.cache_path.empty() && save && result &&
          result->ok()) {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(request.cache_path).parent_path(),
                                            ec);
        // A failed cache write, even one that throws, only costs a rebuild next time: the
        // space just built is kept.
        try {
          (void)save(result->value(), request.cache_path);
        } catch (...) {
        }
      }
    } catch (const std::exception& e) {
      result = Result<SpaceView>(Error{e.what()});
    } catch (...) {
      result = Result<SpaceView>(Error{"unknown exception"});
    }
    if (elapsed < 0) elapsed = seconds_since_start();
    {
      std::lock_guard<std::mutex> lock(job.mutex);
      job.result = std::move(result);
      job.elapsed_s = elapsed;
    }
    job.finished = true;
  });
}

std::optional<Result<SpaceView>> build_job_take_result(BuildJob& job) {
  if (!job.finished) return std::nullopt;
  if (job.worker.joinable()) job.worker.join();
  std::lock_guard<std::mutex> lock(job.mutex);
  std::optional<Result<SpaceView>> out = std::move(job.result);
  job.result.reset();
  return out;
}

bool build_job_running(const BuildJob& job) { return job.worker.joinable() && !job.finished; }

std::string build_job_stage(BuildJob& job) {
  std::lock_guard<std::mutex> lock(job.mutex);
  return job.stage;
}

}  // namespace manimo::ui
