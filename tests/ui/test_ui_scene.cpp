// The scene the editor asks render/ to draw: interpolated poses, cyclic carry-over,
// preview beside or over the synthesis, trails.
#include <doctest/doctest.h>

#include "core/bvh/bvh.h"
#include "core/motion/root_motion.h"
#include "fake_engine.h"
#include "synthetic_motion.h"
#include "test_support.h"
#include "ui/actions/editor_actions.h"
#include "ui/actions/scene_builder.h"
#include "ui_test_harness.h"

using namespace manimo;
using namespace manimo::ui;

TEST_CASE("pose_at blends positions between the two nearest frames") {
  const Motion m = test::tiny_motion(10);  // root z = 2 cm per frame
  Playback p;
  playback_set_motion(p, 10, m.frame_time_s, false);
  p.time_s = 2.5 * m.frame_time_s;
  const render::SkeletonPose pose = pose_at(m, p, render::kSynthesisedColor, false);
  REQUIRE(pose.joint_positions.size() == 3);
  CHECK(pose.joint_positions[0].z() == doctest::Approx(5.0));
  CHECK(pose.joint_positions[0].y() == doctest::Approx(90));
  CHECK(pose.joint_positions[1].y() == doctest::Approx(110));
}

TEST_CASE("a cyclic motion keeps walking across the loop instead of jumping back") {
  const Motion m = test::tiny_motion(10);  // one cycle = 10 frames, 2 cm each: 20 cm
  Playback p;
  playback_set_motion(p, 10, m.frame_time_s, true);
  p.time_s = 9.5 * m.frame_time_s;  // between the last frame and the next cycle's first
  const double mid = pose_at(m, p, render::kSynthesisedColor, false).joint_positions[0].z();
  CHECK(mid == doctest::Approx(19.0));        // 18 (frame 9) halfway to 20 (frame 0 + one cycle)
  playback_advance(p, 1.0 * m.frame_time_s);  // wraps: frame 0.5 of the second loop
  CHECK(p.loops_completed == 1);
  const double after = pose_at(m, p, render::kSynthesisedColor, false).joint_positions[0].z();
  CHECK(after == doctest::Approx(21.0));
}

// Every joint with six channels, as in the Bandai clips: constant position channels are
// offsets, so those joints keep their bones; only the translating Hips floats.
Motion six_channel_chain(int frames) {
  Skeleton s = test::chain_skeleton();
  for (Joint& j : s.joints)
    j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                  Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  Motion m = make_rest_motion(s, frames, 1.0 / 30.0);
  for (int f = 0; f < frames; ++f) m.translation(f, 1) = Eigen::Vector3d(0, 90, 3.0 * f);
  return m;
}

TEST_CASE("joints whose position channels hold constant offsets keep their bones") {
  const Motion m = six_channel_chain(12);
  CHECK(translating_joints(m) == std::vector<bool>{false, true, false, false, false});
  Playback p;
  playback_set_motion(p, 12, m.frame_time_s, false);
  p.time_s = 4 * m.frame_time_s;
  const render::SkeletonPose pose = pose_at(m, p, render::kPreviewColor, false);
  // joint_Root is a root, Hips floats (no bone up from the floor); Spine, Shoulder, Wrist
  // hang from their parents.
  CHECK(pose.parents == std::vector<int>{-1, -1, 1, 2, 3});
  CHECK(pose.follow_joint == 1);  // the camera follows the walking Hips, not the static root
  CHECK(pose.joint_positions[1].z() == doctest::Approx(12.0));
  CHECK(pose.joint_positions[0].z() == doctest::Approx(0.0));
  // The cached path gives the same pose.
  EditorState st;
  st.synth.active = true;
  st.synth.output.motion = m;
  st.synth.motion_revision = 1;
  st.playback = p;
  render::ViewRequest cached, fresh;
  fill_scene(st, cached);
  fill_scene(static_cast<const EditorState&>(st), fresh);
  REQUIRE(cached.skeletons.size() == 1);
  CHECK(cached.skeletons[0].parents == pose.parents);
  CHECK(cached.skeletons[0].follow_joint == 1);
  CHECK(fresh.skeletons[0].parents == pose.parents);
}

TEST_CASE("a real Bandai walk is drawn with its bones and followed at the hips") {
  MANIMO_REQUIRE_BANDAI(dir);
  auto r = read_bvh(dir + "/dataset-2_walk_normal_001.bvh");
  REQUIRE_MESSAGE(r.ok(), r.error());
  const Motion& m = r->motion;
  Playback p;
  playback_set_motion(p, m.frame_count, m.frame_time_s, false);
  const render::SkeletonPose pose = pose_at(m, p, render::kPreviewColor, false);
  int bones = 0;
  for (int parent : pose.parents) bones += parent >= 0 ? 1 : 0;
  CHECK(bones == m.joint_count() - 2);  // all but joint_Root (a root) and Hips (floats)
  CHECK(m.skeleton().joints[pose.follow_joint].name == "Hips");
  REQUIRE(right_wrist_joint(m.skeleton()) >= 0);  // its trail and the plot's wrist quantities
  CHECK(m.skeleton().joints[right_wrist_joint(m.skeleton())].name == "Hand_R");
}

TEST_CASE("the preview stands beside the synthesis, or over it as a ghost") {
  EditorState s;
  s.synth.active = true;
  s.synth.output.motion = test::tiny_motion(10);
  s.preview.active = true;
  s.preview.motion = test::tiny_motion(10);
  playback_set_motion(s.playback, 10, 1.0 / 30, false);
  s.options.show_trails = false;
  render::ViewRequest side;
  fill_scene(s, side);
  REQUIRE(side.skeletons.size() == 2);
  CHECK(side.skeletons[1].label == "preview");
  CHECK_FALSE(side.skeletons[1].ghost);
  const double dx =
      side.skeletons[1].joint_positions[0].x() - side.skeletons[0].joint_positions[0].x();
  CHECK(dx > 0);  // offset along +X by about the body's height
  CHECK(side.trails.empty());
  s.options.show_ghost = true;
  render::ViewRequest ghost;
  fill_scene(s, ghost);
  REQUIRE(ghost.skeletons.size() == 2);
  CHECK(ghost.skeletons[1].ghost);
  CHECK(ghost.skeletons[1].color.a == render::kGhostColor.a);
  CHECK(ghost.skeletons[1].joint_positions[0].x() ==
        doctest::Approx(ghost.skeletons[0].joint_positions[0].x()));
}

namespace {
bool same_color(const render::Rgba& a, const render::Rgba& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

// Every number fill_scene produced, compared with == (the cache must not change a bit).
bool same_scene(const render::ViewRequest& a, const render::ViewRequest& b) {
  if (a.skeletons.size() != b.skeletons.size() || a.trails.size() != b.trails.size()) return false;
  for (size_t i = 0; i < a.skeletons.size(); ++i) {
    const render::SkeletonPose &p = a.skeletons[i], &q = b.skeletons[i];
    if (p.joint_positions != q.joint_positions || p.end_sites != q.end_sites ||
        p.parents != q.parents || p.label != q.label || p.ghost != q.ghost ||
        !same_color(p.color, q.color))
      return false;
  }
  for (size_t i = 0; i < a.trails.size(); ++i)
    if (a.trails[i].points != b.trails[i].points ||
        !same_color(a.trails[i].color, b.trails[i].color))
      return false;
  return true;
}

// A walk along +Z whose cycle ends with a faster step than it starts: 2 cm a frame plus
// 0.1 cm a frame per frame, so a wrong displacement formula shows.
Motion accelerating_walk(int frames, double x_offset) {
  Motion m = test::tiny_motion(frames, x_offset);
  for (int f = 0; f < frames; ++f)
    m.translation(f, 0) = Eigen::Vector3d(x_offset, 90, 2.0 * f + 0.05 * f * f);
  return m;
}

// An engine whose synthesis at (x, y) is a 10-frame walk standing at x, and whose sample
// i is one standing at 100 i.
struct WalkingEngine {
  test::FakeEngine fake;
  Engine engine;
  WalkingEngine() {
    fake.synth_motion = [](const SpaceView&, const std::vector<double>& p) {
      return accelerating_walk(10, p[0]);
    };
    fake.sample = [](int point) { return accelerating_walk(10, 100.0 * point); };
    fake.neighbors = {0};
    fake.weights = {1};
    engine = fake.hooks();
  }
};

SpaceView two_point_space() {
  SpaceView v;
  v.name = "walks";
  v.frames = 10;
  v.params.cycle = CycleMode::Auto;  // cyclic playback: the loop carry-over uses the displacement
  v.points = {{0, 0, PointKind::SourceClip, -1}, {1, 0, PointKind::SourceClip, -1}};
  v.point_names = {"a", "b"};
  return v;
}
// The two-point space, a walking synthesis standing at x, and sample 1 previewed beside it.
void walk_and_preview(EditorState& s, const Engine& engine, double x) {
  editor_add_space(s, two_point_space(), true);
  REQUIRE(editor_synthesize_at(s, engine, {x, 0}, false));
  REQUIRE(editor_preview_sample(s, engine, 1, true));
}
}  // namespace

TEST_CASE("fill_scene derives trails and the cycle step once per motion, not every frame") {
  EditorState s;
  WalkingEngine walking;
  const Engine& engine = walking.engine;
  walk_and_preview(s, engine, 2);
  REQUIRE(s.playback.cyclic);
  render::ViewRequest first;
  fill_scene(s, first);
  REQUIRE(first.skeletons.size() == 2);
  REQUIRE(first.trails.size() == 4);  // root and wrist trails of both
  const int synth_refreshes = s.synth.scene.refreshes,
            preview_refreshes = s.preview.scene.refreshes;
  CHECK(synth_refreshes == 2);  // the derived values, then the trails' tracks
  CHECK(preview_refreshes == 2);
  // The cycle step of root z = 2 f + 0.05 f^2 over frames 0..9: (z9 - z0) + (z9 - z8).
  const double z9 = 18 + 0.05 * 81, z8 = 16 + 0.05 * 64;
  CHECK(s.synth.scene.cycle_displacement.z() == doctest::Approx(z9 + (z9 - z8)));
  CHECK(s.synth.scene.cycle_displacement.x() == 0);
  CHECK(s.synth.scene.cycle_displacement.y() == 0);

  // Playing on for three loops: every frame equals a fresh derivation, and nothing is
  // recomputed.
  for (int frame = 0; frame < 120; ++frame) {
    playback_advance(s.playback, 1.0 / 40);
    render::ViewRequest cached, fresh;
    fill_scene(s, cached);
    fill_scene(static_cast<const EditorState&>(s), fresh);
    REQUIRE(same_scene(cached, fresh));
  }
  CHECK(s.playback.loops_completed >= 3);
  CHECK(s.synth.scene.refreshes == synth_refreshes);
  CHECK(s.preview.scene.refreshes == preview_refreshes);

  // A new synthesis (same frame count) refreshes the synthesis' cache only.
  REQUIRE(editor_synthesize_at(s, engine, {5, 0}, true));
  render::ViewRequest moved, fresh;
  fill_scene(s, moved);
  fill_scene(static_cast<const EditorState&>(s), fresh);
  CHECK(same_scene(moved, fresh));
  CHECK(s.synth.scene.refreshes == synth_refreshes + 2);
  CHECK(s.preview.scene.refreshes == preview_refreshes);
  REQUIRE(moved.trails.size() == 4);
  CHECK(moved.trails[0].points[3].x() == 5);  // the new walk stands at x = 5
  CHECK(moved.skeletons[0].joint_positions[0].x() == doctest::Approx(5));

  // A new preview refreshes the preview's cache only.
  REQUIRE(editor_preview_sample(s, engine, 0, true));
  render::ViewRequest previewed;
  fill_scene(s, previewed);
  CHECK(s.synth.scene.refreshes == synth_refreshes + 2);
  CHECK(s.preview.scene.refreshes == preview_refreshes + 2);
  render::ViewRequest previewed_fresh;
  fill_scene(static_cast<const EditorState&>(s), previewed_fresh);
  CHECK(same_scene(previewed, previewed_fresh));
}

TEST_CASE("trails are sampled only once shown; options change the scene, not the cache") {
  EditorState s;
  WalkingEngine walking;
  const Engine& engine = walking.engine;
  walk_and_preview(s, engine, 1);
  s.options.show_trails = false;
  render::ViewRequest none;
  fill_scene(s, none);
  CHECK(none.trails.empty());
  CHECK(s.synth.scene.refreshes == 1);
  CHECK_FALSE(s.synth.scene.has_tracks);
  s.options.show_trails = true;
  for (bool ghost : {false, true, false})
    for (bool side : {true, false}) {
      s.options.show_ghost = ghost, s.options.side_by_side = side;
      render::ViewRequest cached, fresh;
      fill_scene(s, cached);
      fill_scene(static_cast<const EditorState&>(s), fresh);
      CHECK(same_scene(cached, fresh));
      CHECK(cached.trails.size() == (ghost ? 2u : 4u));  // a ghost draws no trails
    }
  CHECK(s.synth.scene.refreshes == 2);
  CHECK(s.preview.scene.refreshes == 2);
  // Switching space drops both motions and their caches with them.
  editor_add_space(s, two_point_space(), true);
  CHECK_FALSE(s.synth.scene.valid);
  CHECK_FALSE(s.preview.scene.valid);
}

TEST_CASE("the trails stay under a looping walker: shifted by the same loop displacement") {
  EditorState s;
  WalkingEngine walking;
  const Engine& engine = walking.engine;
  walk_and_preview(s, engine, 2);
  s.options.side_by_side = true;
  REQUIRE(s.playback.cyclic);
  // At the same phase of loop 0 and of loop 3, each skeleton's root relative to the start of
  // its root trail is the same: the trail walks on with the skeleton.
  auto root_minus_trail = [&](int skeleton, int trail) {
    render::ViewRequest req;
    fill_scene(s, req);
    REQUIRE(req.trails.size() == 4);
    Eigen::Vector3d d = req.skeletons[skeleton].joint_positions[0] - req.trails[trail].points[0];
    d.y() = 0;
    return d;
  };
  s.playback.time_s = 0.3 * playback_duration_s(s.playback);
  const Eigen::Vector3d synth0 = root_minus_trail(0, 0), preview0 = root_minus_trail(1, 2);
  s.playback.loops_completed = 3;
  const Eigen::Vector3d synth3 = root_minus_trail(0, 0), preview3 = root_minus_trail(1, 2);
  CHECK((synth3 - synth0).norm() == doctest::Approx(0).epsilon(1e-9));
  CHECK((preview3 - preview0).norm() == doctest::Approx(0).epsilon(1e-9));
  CHECK(s.synth.scene.cycle_displacement.norm() > 10);  // the walk does move per loop
}
