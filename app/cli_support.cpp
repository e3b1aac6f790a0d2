#include "app/cli_support.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/bvh/clip_inputs.h"

namespace manimo::app {

using nlohmann::json;

int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return 1;
}

void add_convention_options(CLI::App* command, ConventionArgs& args) {
  command->add_option("--up", args.up, "Up axis of the clips: auto, y or z")->capture_default_str();
  command->add_option("--unit", args.unit, "Length unit of the clips: auto, cm, m or in")
      ->capture_default_str();
}

Result<std::vector<SourceClip>> read_clips(const std::vector<std::string>& files,
                                           const ConventionArgs& convention,
                                           const std::string& command) {
  auto choice = parse_convention_choice(convention.up, convention.unit);
  if (!choice) return Error{choice.error()};
  std::vector<std::string> warnings, notes;
  auto clips = read_source_clips(files, warnings, notes, *choice);
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const std::string prefix = command.empty() ? "note: " : command + ": note: ";
  for (const std::string& n : notes) std::fprintf(stderr, "%s%s\n", prefix.c_str(), n.c_str());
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
    // strtod, not stod: a subnormal such as 1e-320 is a number (stod calls it out of range).
    char* end = nullptr;
    const double x = part.empty() ? 0.0 : std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || std::isnan(x))
      return Error{"--at: '" + part + "' is not a number (expected X,Y[,...])"};
    if (!std::isfinite(x)) return Error{"--at: '" + part + "' is not a finite number"};
    v.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return Eigen::VectorXd(
      Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
}

std::string assets_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("MANIMO_ASSETS"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "manimo" / "assets";
    if (fs::is_directory(installed / "demo", ec)) return installed.string();
  }
  return MANIMO_ASSETS_DIR;
}

}  // namespace manimo::app
