#include "app/cli_support.h"

#include <cmath>
#include <cstdio>

#include "core/bvh/clip_inputs.h"

namespace manimo::app {

using nlohmann::json;

int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return 1;
}

Result<std::vector<SourceClip>> read_clips(const std::vector<std::string>& files) {
  std::vector<std::string> warnings;
  auto clips = read_source_clips(files, warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return clips;
}

json coords_json(const Eigen::MatrixXd& m, int row) {
  json a = json::array();
  for (int c = 0; c < m.cols(); ++c) a.push_back(m(row, c));
  return a;
}

std::string sample_name(const Space& s, int i) {
  return i < s.clip_count() ? s.clips[i].name : "sample_" + std::to_string(i);
}

Result<Eigen::VectorXd> parse_point(const std::string& text) {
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
      return Error{"--at: '" + part + "' is not a number (expected X,Y[,...])"};
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return Eigen::VectorXd(
      Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
}

}  // namespace manimo::app
