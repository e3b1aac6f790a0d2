// `manimo convert IN.bvh OUT.bvh`: read and write again (hierarchy and channel order kept).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_numbers.h"
#include "core/bvh/bvh.h"

namespace manimo::app {
namespace {

using nlohmann::json;

void print_warnings(const BvhReadResult& r) {
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

int run_convert(const std::string& in, const std::string& out) {
  const Result<BvhReadResult> r = read_bvh(in);
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error().c_str());
    return 1;
  }
  print_warnings(*r);
  const Status s = write_bvh(out, r->motion);
  if (!s) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return 1;
  }
  std::printf("%s: wrote %d joints, %d frames\n", out.c_str(), r->motion.joint_count(),
              r->motion.frame_count);
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& cli, Action& action) {
  auto paths = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* convert = cli.add_subcommand("convert", "Read a BVH file and write it again");
  convert->add_option("in", paths->first, "input BVH file")->required();
  convert->add_option("out", paths->second, "output BVH file (written atomically)")->required();
  convert->callback(
      [&action, paths] { action = [paths] { return run_convert(paths->first, paths->second); }; });
}

}  // namespace manimo::app
