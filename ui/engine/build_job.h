// A space build (or a cached space opened) as a background Job (ui/engine/job.h). The
// engine's hooks run on the worker and touch nothing but their own inputs and the job.
#pragma once
#include <optional>
#include <string>

#include "ui/engine/job.h"
#include "ui/model/engine.h"

namespace manimo::ui {

struct BuildJob : Job<SpaceView> {
  BuildRequest request;
  double build_s = 0;  // the build's time, without the cache write (set by the worker)

  BuildJob() = default;
  // The worker writes build_s: it is stopped and joined before this part of the job goes
  // (~Job would join only after these members were destroyed).
  ~BuildJob() {
    cancel = true;
    if (worker.joinable()) worker.join();
  }
};

// Starts `engine.build_space(request)` (or `open_space(request.open_path)`) on a new
// thread; a fresh build is then saved to request.cache_path when that is set.
void build_job_start(BuildJob& job, const Engine& engine, BuildRequest request);
inline std::optional<Result<SpaceView>> build_job_take_result(BuildJob& job) {
  return job_take_result<SpaceView>(job);
}
inline bool build_job_running(const BuildJob& job) { return job_running<SpaceView>(job); }
inline std::string build_job_stage(BuildJob& job) { return job_stage(job); }

}  // namespace manimo::ui
