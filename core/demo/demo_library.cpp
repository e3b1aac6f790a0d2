#include "core/demo/demo_library.h"

#include <filesystem>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/demo/demo_grab.h"
#include "core/demo/demo_spaces.h"
#include "core/demo/demo_step_over.h"
#include "core/demo/demo_walk.h"

namespace manimo {

namespace {
nlohmann::json vec3(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json timing(const Motion& m) {
  return {{"frames", m.frame_count}, {"frame_time_s", m.frame_time_s}, {"fps", m.fps()}};
}

DemoClip grab_clip(const GrabTarget& t) {
  DemoClip c;
  c.group = "grab";
  c.name = t.name;
  c.motion = make_grab_motion(t.target_cm);
  const GrabLean lean = grab_lean_for(t.target_cm);
  c.parameters = {
      {"type", "grab"},
      {"name", t.name},
      {"file", t.name + ".bvh"},
      {"hand", "right"},
      {"target_cm", vec3(t.target_cm)},
      {"row", t.row_name},
      {"column", t.column_name},
      {"grid_row", t.row},
      {"grid_column", t.column},
      {"reach_frames", GrabTiming::reach_frames},
      {"lean_deg", lean.lean_deg},
      {"twist_deg", lean.twist_deg},
      {"timing", timing(c.motion)},
      {"note",
       "target_cm is where the right wrist (RightHand joint) ends, in world "
       "coordinates (cm, Y up, facing +Z); the root stays at x = z = 0"},
  };
  return c;
}

DemoClip walk_clip(const WalkParams& p) {
  DemoClip c;
  c.group = "walk";
  c.name = p.name;
  c.motion = make_walk_motion(p);
  const WalkStyleShape s = walk_style_shape(p.style);
  c.parameters = {
      {"type", "walk"},
      {"name", p.name},
      {"file", p.name + ".bvh"},
      {"style", walk_style_name(p.style)},
      {"stride_cm", p.stride_cm},
      {"speed_cm_s", p.speed_cm_s},
      {"amplitude", p.amplitude},
      {"cycle_s", p.cycle_s()},
      {"cycles", p.cycles},
      {"stance_fraction", kWalkStanceFraction},
      {"foot_plant_x_cm", s.foot_x_cm},
      {"arm_swing_deg", p.amplitude * s.arm_swing_deg},
      {"hip_sway_cm", p.amplitude * s.hip_sway_cm},
      {"pelvis_roll_deg", p.amplitude * s.pelvis_roll_deg},
      {"pelvis_yaw_deg", p.amplitude * s.pelvis_yaw_deg},
      {"timing", timing(c.motion)},
      {"note",
       "stride_cm is one gait cycle (two steps); the root moves along +Z at "
       "speed_cm_s; the left heel strikes at t = 0 (steady gait from the first frame)"},
  };
  return c;
}

DemoClip step_over_clip(const StepOverParams& p) {
  DemoClip c;
  c.group = "step_over";
  c.name = p.name;
  c.motion = make_step_over_motion(p);
  c.parameters = {
      {"type", "step-over"},
      {"name", p.name},
      {"file", p.name + ".bvh"},
      {"leading_foot", "left"},
      {"obstacle",
       {{"height_cm", StepOverObstacle::height_cm},
        {"near_z_cm", StepOverObstacle::near_z_cm},
        {"far_z_cm", StepOverObstacle::far_z_cm}}},
      {"left_clearance", p.left_level},
      {"right_clearance", p.right_level},
      {"left_clearance_cm", p.left_clearance_cm},
      {"right_clearance_cm", p.right_clearance_cm},
      {"left_peak_sole_height_cm", step_over_planned_peak_cm(p.left_clearance_cm)},
      {"right_peak_sole_height_cm", step_over_planned_peak_cm(p.right_clearance_cm)},
      {"timing", timing(c.motion)},
      {"note",
       "clearance_cm: how far each foot's sole passes above the obstacle's top; the "
       "peak sole height is obstacle height + clearance (cm above the ground)"},
  };
  return c;
}
}  // namespace

const std::vector<DemoGroup>& demo_groups() {
  static const std::vector<DemoGroup> groups = {{"grab", "grabs", "grab"},
                                                {"walk", "walks", "walk"},
                                                {"step_over", "step-overs", "step-over"}};
  return groups;
}

std::vector<DemoClip> make_demo_clips() {
  std::vector<DemoClip> clips;
  for (const GrabTarget& t : demo_grab_targets()) clips.push_back(grab_clip(t));
  for (const WalkParams& p : demo_walk_set()) clips.push_back(walk_clip(p));
  for (const StepOverParams& p : demo_step_over_set()) clips.push_back(step_over_clip(p));
  return clips;
}

nlohmann::json demo_library_index(const std::vector<DemoClip>& clips) {
  nlohmann::json groups = nlohmann::json::array();
  for (const DemoGroup& g : demo_groups()) {
    nlohmann::json files = nlohmann::json::array();
    for (const DemoClip& c : clips)
      if (c.group == g.directory)
        files.push_back({{"name", c.name},
                         {"bvh", std::string(g.directory) + "/" + c.name + ".bvh"},
                         {"sidecar", std::string(g.directory) + "/" + c.name + ".json"}});
    groups.push_back(
        {{"name", g.space_name}, {"type", g.type}, {"directory", g.directory}, {"clips", files}});
  }
  return {{"library", "manimo demo"},
          {"generator", "manimo generate-demo DIR"},
          {"skeleton", {{"joints", 17}, {"units", "cm"}, {"up", "+Y"}, {"forward", "+Z"}}},
          {"groups", groups}};
}

std::string format_demo_json(const nlohmann::json& j) { return j.dump(2) + "\n"; }

std::string format_demo_readme() {
  return R"(# Manimo demo library

Generated by `manimo generate-demo DIR` (core/demo/demo_library.h); do not edit by hand: a test
checks that the generator still writes exactly these files. Regenerate with
`manimo generate-demo assets/demo`.

All clips use one 17-joint skeleton (the paper's Fig. 1): `Hips` (3 position + 3 rotation
channels) and Spine, Chest, Neck, Head, Left/Right UpperArm, Forearm, Hand, Left/Right
Thigh, Shin, Foot (3 rotation channels each, `Zrotation Xrotation Yrotation`). Centimetres,
Y up, the character faces +Z (its left is +X); End Sites at the head top, hand tips and toes.
60 frames per second.

`library.json` lists the three groups the editor opens as spaces. Each `NAME.bvh` has a
sidecar `NAME.json` with the parameters it was generated from (the ground truth for
evaluation):

- `grab/` (9): the right hand reaches from the rest pose to a target on a 3x3 grid in front
  of the body (rows high/middle/low at 150/120/90 cm, columns right/center/left at
  x = -50/-20/+10 cm, 40 cm in front). Two-bone IK arm, body lean toward far and low
  targets, quintic ease-in/out over 1.2 s, then a 0.3 s hold. Sidecar: `target_cm` (where
  the RightHand joint ends, world coordinates), `row`, `column`, `lean_deg`, `twist_deg`.
- `walk/` (12): walk cycles in three styles (`normal`, `big_arm_swing`, `catwalk`: feet
  crossing the midline, more hip sway), each with 4 variations of stride, speed and
  amplitude; 4 gait cycles per clip, steady gait from the first frame (left heel strike at
  t = 0), root moving along +Z. Stance feet are planted in world space and the legs solved
  with IK. Sidecar: `style`, `stride_cm` (one cycle = two steps), `speed_cm_s`,
  `amplitude`, `cycle_s`, and the derived arm swing, hip sway and pelvis angles.
- `step_over/` (9): the character steps over a 20 cm high bar (z = 25..35 cm), left foot
  first, and stands again beyond it; a 3x3 grid of left-foot and right-foot clearance
  (low/medium/high = 5/15/30 cm above the bar). Sidecar: `leading_foot`, `obstacle`,
  `left_clearance(_cm)`, `right_clearance(_cm)`, `left/right_peak_sole_height_cm`.

`spaces/` holds the three spaces prebuilt from these clips with the editor's demo build
parameters (core/demo/demo_spaces.h): `GROUP.space` and `GROUP.json`, whose `key` covers the
parameters and the clips' names and bytes. The editor opens a prebuilt space when its key
matches the current clips, so start-up needs no build; otherwise it builds the space.
)";
}

Result<DemoLibraryReport> write_demo_library(const std::string& dir) {
  namespace fs = std::filesystem;
  DemoLibraryReport report;
  for (const DemoGroup& g : demo_groups()) {
    std::error_code ec;
    const fs::path p = fs::path(dir) / g.directory;
    fs::create_directories(p, ec);
    if (ec) return Error{p.string() + ": cannot create directory: " + ec.message()};
  }
  const std::vector<DemoClip> clips = make_demo_clips();
  for (const DemoClip& c : clips) {
    const std::string stem = (fs::path(dir) / c.group / c.name).string();
    const std::string bvh = format_bvh(c.motion);
    if (Status s = write_file_atomically(stem + ".bvh", bvh); !s) return Error{s.error()};
    const std::string json = format_demo_json(c.parameters);
    if (Status s = write_file_atomically(stem + ".json", json); !s) return Error{s.error()};
    report.clip_count += 1;
    report.file_count += 2;
    report.byte_count += bvh.size() + json.size();
  }
  const std::string readme = format_demo_readme();
  if (Status s = write_file_atomically((fs::path(dir) / "README.md").string(), readme); !s)
    return Error{s.error()};
  report.file_count += 1;
  report.byte_count += readme.size();
  const std::string index = format_demo_json(demo_library_index(clips));
  if (Status s = write_file_atomically((fs::path(dir) / "library.json").string(), index); !s)
    return Error{s.error()};
  report.file_count += 1;
  report.byte_count += index.size();
  // The prebuilt spaces last: they are built from the files just written, read back.
  Result<DemoSpacesReport> spaces = write_demo_spaces(dir);
  if (!spaces) return Error{spaces.error()};
  report.space_count = spaces->space_count;
  report.file_count += spaces->file_count;
  report.byte_count += spaces->byte_count;
  return report;
}

}  // namespace manimo
