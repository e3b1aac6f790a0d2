// Progress reports and cancellation for long work (builds, preprocessing).
#pragma once
#include <atomic>
#include <functional>
#include <string>

namespace manimo {

// Called with the fraction done (0..1) and the stage's name; may be empty.
using ProgressFn = std::function<void(double fraction, const std::string& stage)>;

// Set (by another thread) to ask long work to stop; nullptr: the work cannot be cancelled.
// The long loops check it every few milliseconds of work and then return kCancelledError.
using CancelFlag = const std::atomic<bool>*;
inline bool cancel_requested(CancelFlag cancel) {
  return cancel && cancel->load(std::memory_order_relaxed);
}
// The error text of work stopped by its cancel flag (the editor shows it as "cancelled").
inline constexpr const char* kCancelledError = "build cancelled";

}  // namespace manimo
