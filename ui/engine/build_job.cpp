#include "ui/engine/build_job.h"

#include <chrono>
#include <filesystem>

namespace manimo::ui {

void build_job_start(BuildJob& job, const Engine& engine, BuildRequest request) {
  job.request = request;
  job.build_s = 0;
  // The worker gets copies of the hooks and the request: nothing it reads changes under it.
  auto build = engine.build_space;
  auto open = engine.open_space;
  auto save = engine.save_space;
  job_start<SpaceView>(
      job,
      [&job, build, open, save,
       request = std::move(request)](JobControl& control) -> Result<SpaceView> {
        // A build runs at a lower priority; opening a space file is short (a few hundred ms)
        // and keeps normal priority, so a loaded machine does not starve the start-up spaces.
        if (request.open_path.empty()) lower_current_thread_priority();
        const auto start = std::chrono::steady_clock::now();
        auto seconds_since_start = [start] {
          return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        };
        if (!request.open_path.empty() && open) {
          job_set_stage(control, "opening " + request.open_path);
          Result<SpaceView> opened = open(request.open_path);
          job.build_s = seconds_since_start();
          return opened;
        }
        if (!build) return Error{"building is not available in this build of the editor"};
        auto progress = [&control](double fraction, const std::string& stage) {
          control.progress = fraction;
          job_set_stage(control, stage);
        };
        Result<SpaceView> result = build(request, progress, control.cancel);
        job.build_s = seconds_since_start();
        // Caching a fresh build is the worker's job too: the write (and its fsync) stays off the
        // UI thread. A failed cache write, even one that throws, only costs a rebuild next time.
        if (!request.cache_path.empty() && save && result.ok()) {
          std::error_code ec;
          std::filesystem::create_directories(
              std::filesystem::path(request.cache_path).parent_path(), ec);
          try {
            (void)save(result.value(), request.cache_path);
          } catch (...) {
          }
        }
        return result;
      });
}

}  // namespace manimo::ui
