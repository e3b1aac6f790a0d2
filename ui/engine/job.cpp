#include "ui/engine/job.h"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace manimo::ui {

void job_set_stage(JobControl& control, const std::string& stage) {
  std::lock_guard<std::mutex> lock(control.mutex);
  control.stage = stage;
}

std::string job_stage(JobControl& control) {
  std::lock_guard<std::mutex> lock(control.mutex);
  return control.stage;
}

void lower_current_thread_priority() {
#if defined(__linux__)
  // Linux applies setpriority to one thread when given its thread id.
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 5);
#endif
}

}  // namespace manimo::ui
