#include "ui/actions/scene_builder.h"

#include <algorithm>
#include <cmath>

#include "core/motion/kinematics.h"
#include "core/motion/root_motion.h"

namespace manimo::ui {

namespace {

// How far apart to stand two skeletons side by side: a bit more than the body's height.
double side_by_side_offset(const Motion& m) {
  const WorldPose pose = forward_kinematics(m, 0);
  double lo = 1e300, hi = -1e300;
  for (const auto& p : pose.positions) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
  return std::max(1.0, 0.6 * (hi - lo));
}

// Brings `c` up to date with revision `revision` of `m` (called only for a non-empty motion);
// the trails' tracks only when they are to be drawn.
void refresh_scene_cache(MotionSceneCache& c, const Motion& m, std::uint64_t revision,
                         bool want_tracks) {
  if (!c.valid || c.motion_revision != revision || c.frame_count != m.frame_count ||
      c.joint_count != m.joint_count()) {
    c.valid = true;
    c.motion_revision = revision;
    c.frame_count = m.frame_count;
    c.joint_count = m.joint_count();
    c.root_joint = moving_root_joint(m);
    c.wrist_joint = right_wrist_joint(m.skeleton());
    c.floating = translating_joints(m);
    c.cycle_displacement = cycle_displacement(m, c.root_joint);
    c.side_by_side_offset_cm = side_by_side_offset(m);
    c.has_tracks = false;
    c.tracks = {};
    ++c.refreshes;
  }
  if (want_tracks && !c.has_tracks) {
    c.tracks = root_wrist_tracks(m, c.root_joint, c.wrist_joint);
    c.has_tracks = true;
    ++c.refreshes;
  }
}

}  // namespace

render::SkeletonPose pose_at(const Motion& motion, const Playback& playback, render::Rgba color,
                             bool ghost, const Eigen::Vector3d& offset) {
  MotionSceneCache derived;
  if (motion.frame_count > 0 && motion.joint_count() > 0)
    refresh_scene_cache(derived, motion, 0, false);
  return pose_at(motion, playback, color, ghost, offset, derived);
}

render::SkeletonPose pose_at(const Motion& motion, const Playback& playback, render::Rgba color,
                             bool ghost, const Eigen::Vector3d& offset,
                             const MotionSceneCache& derived) {
  if (motion.frame_count <= 0 || motion.joint_count() == 0) return {};
  const Eigen::Vector3d& cycle_step = derived.cycle_displacement;
  Playback p = playback;
  if (p.frame_count != motion.frame_count)
    playback_set_motion(p, motion.frame_count, motion.frame_time_s, p.cyclic);
  const FramePosition fp = playback_frame_position(p);
  const WorldPose a = forward_kinematics(motion, fp.frame_a);
  const WorldPose b = forward_kinematics(motion, fp.frame_b);
  // The wrap from the last frame to the first happens one cycle further on.
  Eigen::Vector3d carry = offset;
  Eigen::Vector3d step = Eigen::Vector3d::Zero();
  if (p.cyclic) {
    carry += cycle_step * p.loops_completed;
    if (fp.frame_b < fp.frame_a) step = cycle_step;
  }
  WorldPose blended = a;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    blended.positions[i] = carry + (1 - fp.t) * a.positions[i] + fp.t * (b.positions[i] + step);
    blended.end_sites[i] = carry + (1 - fp.t) * a.end_sites[i] + fp.t * (b.end_sites[i] + step);
  }
  return render::make_skeleton_pose(motion.skeleton(), blended, color, ghost, derived.floating,
                                    derived.root_joint);
}

namespace {
// The trails of one motion from its cached tracks, moved by `offset` and, for a looping
// cycle, by the same loop displacement pose_at carries the skeleton by (so the trails stay
// under the walker); the root's stays on the ground.
void add_trails(const MotionSceneCache& c, const Playback& playback, render::Rgba color,
                Eigen::Vector3d offset, render::ViewRequest& req) {
  if (c.frame_count < 2 || c.joint_count == 0) return;
  if (playback.cyclic) offset += c.cycle_displacement * playback.loops_completed;
  render::Trail root_trail{{}, {color.r, color.g, color.b, 0.6f}};
  root_trail.points.reserve(c.tracks.root_ground.size());
  for (const Eigen::Vector3d& p : c.tracks.root_ground) {
    Eigen::Vector3d r = p + offset;
    r.y() = 0;  // the ground track
    root_trail.points.push_back(r);
  }
  req.trails.push_back(std::move(root_trail));
  if (c.wrist_joint < 0) return;
  render::Trail hand_trail{{}, {color.r, color.g, color.b, 0.95f}};
  hand_trail.points.reserve(c.tracks.wrist.size());
  for (const Eigen::Vector3d& p : c.tracks.wrist) hand_trail.points.push_back(p + offset);
  req.trails.push_back(std::move(hand_trail));
}

// Which caches fill_scene_from will read, and whether it draws their trails.
struct SceneNeeds {
  bool synth = false, synth_tracks = false, preview = false, preview_tracks = false;
};
SceneNeeds scene_needs(const EditorState& state) {
  SceneNeeds n;
  n.synth = state.synth.active && state.synth.output.motion.frame_count > 0;
  n.preview = state.preview.active && state.preview.motion.frame_count > 0;
  n.synth_tracks = n.synth && state.options.show_trails;
  n.preview_tracks =
      n.preview && state.options.show_trails && !(n.synth && state.options.show_ghost);
  return n;
}

// The frame's skeletons and trails, with what is derived from each motion taken from the
// caches (up to date for the state's motions).
void fill_scene_from(const EditorState& state, const SceneNeeds& needs,
                     const MotionSceneCache& synth_cache, const MotionSceneCache& preview_cache,
                     render::ViewRequest& req) {
  const bool synth = needs.synth, preview = needs.preview;
  if (synth) {
    const Motion& m = state.synth.output.motion;
    req.skeletons.push_back(pose_at(m, state.playback, render::kSynthesisedColor, false,
                                    Eigen::Vector3d::Zero(), synth_cache));
    req.skeletons.back().label = "synthesised";
    if (needs.synth_tracks)
      add_trails(synth_cache, state.playback, render::kSynthesisedColor, Eigen::Vector3d::Zero(),
                 req);
  }
  if (preview) {
    const Motion& m = state.preview.motion;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    const bool ghost = synth && state.options.show_ghost;
    if (synth && !ghost && state.options.side_by_side)
      offset.x() = preview_cache.side_by_side_offset_cm;
    req.skeletons.push_back(pose_at(m, state.playback,
                                    ghost ? render::kGhostColor : render::kPreviewColor, ghost,
                                    offset, preview_cache));
    req.skeletons.back().label = ghost ? "ghost" : "preview";
    if (needs.preview_tracks)
      add_trails(preview_cache, state.playback, render::kPreviewColor, offset, req);
  }
}

// A strip's motions side by side along +X, a body's width apart, in the synthesis colour:
// they replace the synthesis and preview while the strip is shown. In the side view the row
// runs along -Z (left to right seen from +X) and 1.5 times as far apart: a stride seen from
// the side is wider than a body seen from the front.
void fill_strip(const EditorState& state, const std::vector<MotionSceneCache>& caches,
                render::ViewRequest& req) {
  const StripState& s = state.strip;
  if (s.motions.empty() || caches.size() != s.motions.size()) return;
  const double step = caches[0].side_by_side_offset_cm * (s.side_view ? 1.5 : 1.0);
  for (size_t i = 0; i < s.motions.size(); ++i) {
    const double along = step * static_cast<double>(i);
    const Eigen::Vector3d offset =
        s.side_view ? Eigen::Vector3d(0, 0, -along) : Eigen::Vector3d(along, 0, 0);
    req.skeletons.push_back(
        pose_at(s.motions[i], state.playback, render::kSynthesisedColor, false, offset, caches[i]));
    req.skeletons.back().label = "strip " + std::to_string(i + 1);
    if (state.options.show_trails)
      add_trails(caches[i], state.playback, render::kSynthesisedColor, offset, req);
  }
}

// The wrist target as a 3-D cross with a ring facing up (trails: lines the view already
// draws), yellow, orange when the space cannot reach it.
void add_target_marker(const TargetState& t, render::ViewRequest& req) {
  if (!t.enabled || !t.solved) return;
  const Eigen::Vector3d c(t.world[0], t.world[1], t.world[2]);
  const render::Rgba colour =
      t.outside ? render::Rgba{1.0f, 0.45f, 0.1f, 1.0f} : render::Rgba{1.0f, 0.9f, 0.2f, 1.0f};
  constexpr double kArm = 7;  // cm
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[a] = kArm;
    req.trails.push_back(render::Trail{{c - d, c + d}, colour});
  }
  render::Trail ring{{}, colour};
  for (int i = 0; i <= 24; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / 24;
    ring.points.push_back(c +
                          Eigen::Vector3d(0.6 * kArm * std::cos(a), 0, 0.6 * kArm * std::sin(a)));
  }
  req.trails.push_back(std::move(ring));
}

bool strip_shown(const EditorState& state) {
  return state.strip.active && !state.strip.motions.empty() &&
         state.strip.motions[0].frame_count > 0;
}

}  // namespace

void fill_scene(EditorState& state, render::ViewRequest& req) {
  if (strip_shown(state)) {
    StripState& s = state.strip;
    s.scene.resize(s.motions.size());
    for (size_t i = 0; i < s.motions.size(); ++i)
      refresh_scene_cache(s.scene[i], s.motions[i], s.revision, state.options.show_trails);
    fill_strip(state, s.scene, req);
    return;
  }
  const SceneNeeds n = scene_needs(state);
  if (n.synth)
    refresh_scene_cache(state.synth.scene, state.synth.output.motion, state.synth.motion_revision,
                        n.synth_tracks);
  if (n.preview)
    refresh_scene_cache(state.preview.scene, state.preview.motion, state.preview.motion_revision,
                        n.preview_tracks);
  fill_scene_from(state, n, state.synth.scene, state.preview.scene, req);
  add_target_marker(state.target, req);
}

void fill_scene(const EditorState& state, render::ViewRequest& req) {
  if (strip_shown(state)) {
    std::vector<MotionSceneCache> caches(state.strip.motions.size());
    for (size_t i = 0; i < caches.size(); ++i)
      refresh_scene_cache(caches[i], state.strip.motions[i], 0, state.options.show_trails);
    fill_strip(state, caches, req);
    return;
  }
  const SceneNeeds n = scene_needs(state);
  MotionSceneCache synth, preview;
  if (n.synth) refresh_scene_cache(synth, state.synth.output.motion, 0, n.synth_tracks);
  if (n.preview) refresh_scene_cache(preview, state.preview.motion, 0, n.preview_tracks);
  fill_scene_from(state, n, synth, preview, req);
  add_target_marker(state.target, req);
}

}  // namespace manimo::ui
