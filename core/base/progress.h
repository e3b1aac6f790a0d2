// Progress reports and cancellation for long work (builds, preprocessing).
#pragma once
#include <functional>
#include <string>

namespace manimo {

// Called with the fraction done (0..1) and the stage's name; may be empty.
using ProgressFn = std::function<void(double fraction, const std::string& stage)>;

}  // namespace manimo
