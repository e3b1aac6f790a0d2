// "X,Y[,...]" as the control commands take points (--at, --from, --to).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace manimo::app {

// Errors name the option and the part that is not a number.
inline Result<std::vector<double>> parse_point_list(const std::string& text,
                                                    const std::string& option) {
  std::vector<double> v;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(part, &used);
    } catch (...) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(x))
      return Error{option + ": '" + part + "' is not a number (expected X,Y[,...])"};
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return v;
}

}  // namespace manimo::app
