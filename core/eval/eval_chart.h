// The PNG chart of `manimo eval`: per held-out clip (and the mean), the DTW joint error of
// synthesis next to the three baselines, as grouped bars on a common scale.
#pragma once
#include <string>

#include "core/base/result.h"
#include "core/eval/evaluation.h"

namespace manimo {

// RGB pixels, rows top-down.
struct ChartImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};
ChartImage render_error_chart(const EvalReport& report);

// Renders and writes it atomically. Errors: nothing held out; the file cannot be written.
Status write_error_chart(const std::string& path, const EvalReport& report);

}  // namespace manimo
