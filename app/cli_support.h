// What the subcommands share: one-line failures, reading clips with their warnings, and the
// small JSON and number helpers of their output.
#pragma once
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/source_clip.h"
#include "core/space/space.h"

namespace manimo::app {

// Prints `message` as one line on stderr and returns exit code 1.
int fail(const std::string& message);

// --up auto|y|z and --unit auto|cm|m|in, checked when the command runs.
struct ConventionArgs {
  std::string up = "auto";
  std::string unit = "auto";
};
void add_convention_options(CLI::App* command, ConventionArgs& args);

// Reads clips (any format) through core (core/bvh/clip_inputs.h), printing reader warnings
// and "<command>: note: ..." lines (conventions converted, hierarchies left out) on stderr.
Result<std::vector<SourceClip>> read_clips(const std::vector<std::string>& files,
                                           const ConventionArgs& convention = {},
                                           const std::string& command = "");

// Row `row` of `m` as a JSON array.
nlohmann::json coords_json(const Eigen::MatrixXd& m, int row);

// A sample's display name: the clip's name, or sample_N for a dense sample.
std::string sample_name(const Space& s, int i);

// "X,Y[,...]" as a point of finite numbers (subnormals are numbers); the error names the
// option (--at) and the bad part.
Result<Eigen::VectorXd> parse_point(const std::string& text);

// Where the shipped assets (the demo library) are: $MANIMO_ASSETS when set; else
// ../share/manimo/assets next to the executable (an installed copy, `cmake --install`);
// else the source tree's assets/ the build was configured from (running from the build tree).
std::string assets_dir();

}  // namespace manimo::app
