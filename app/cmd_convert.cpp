// `manimo convert IN OUT [--up ...] [--unit ...]`: any clip format in, BVH or glTF out (a BVH
// source's hierarchies and channel order are kept).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_support.h"
#include "app/commands.h"
#include "app/json_numbers.h"
#include "core/base/utf8.h"
#include "core/bvh/clip_file.h"

namespace manimo::app {
namespace {

using nlohmann::json;

// Every hierarchy is kept; a BVH is written in the source's axes and unit (glTF: Y-up, m).
int run_convert(const std::string& in, const std::string& out, const ConventionArgs& convention) {
  auto choice = parse_convention_choice(convention.up, convention.unit);
  if (!choice) return fail(choice.error());
  const Result<ClipFile> r = read_clip_file(in, *choice);
  if (!r) {
    std::fprintf(stderr, "%s\n", r.error().c_str());
    return 1;
  }
  for (const std::string& w : r->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  for (const std::string& n : r->notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  const Status s = write_clip_file(out, r->motion, r->source);
  if (!s) {
    std::fprintf(stderr, "%s\n", s.error().c_str());
    return 1;
  }
  std::printf("%s: wrote %d joints, %d frames\n", utf8_replacing_invalid(out).c_str(),
              r->motion.joint_count(), r->motion.frame_count);
  return 0;
}

}  // namespace

void add_convert_command(CLI::App& cli, Action& action) {
  auto paths = std::make_shared<std::pair<std::string, std::string>>();
  auto convention = std::make_shared<ConventionArgs>();
  CLI::App* convert =
      cli.add_subcommand("convert", "Read a clip (BVH, FBX, glTF, Collada) and write BVH or glTF");
  convert->add_option("in", paths->first, "input clip file")->required();
  convert->add_option("out", paths->second, "output .bvh, .glb or .gltf (written atomically)")
      ->required();
  add_convention_options(convert, *convention);
  convert->callback([&action, paths, convention] {
    action = [paths, convention] { return run_convert(paths->first, paths->second, *convention); };
  });
}

}  // namespace manimo::app
