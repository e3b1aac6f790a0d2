// The set's body root by majority (core/prep/body_root.h): one odd clip whose translation
// rides on the static top joint does not move it, and folding that clip keeps its poses.
#include <doctest/doctest.h>

#include "core/motion/kinematics.h"
#include "core/prep/body_root.h"
#include "core/prep/preprocess.h"
#include "synthetic_gait.h"

using namespace manimo;

namespace {
// The same walk with the Hips translation moved onto joint_Root (world poses unchanged).
Motion odd_clip(const test::GaitParams& p) {
  Motion m = test::make_gait(p);
  const int root = m.skeleton().find("joint_Root"), hips = m.skeleton().find("Hips");
  for (int f = 0; f < m.frame_count; ++f) {
    Eigen::Vector3d t = m.translation(f, hips) - m.skeleton().joints[hips].offset;
    t.y() = 0;
    m.translation(f, root) = m.skeleton().joints[root].offset + t;
    m.translation(f, hips) -= t;
  }
  return m;
}
}  // namespace

TEST_CASE("the body root is the joint most clips move, not any clip's topmost") {
  test::GaitParams p;
  const Motion a = test::make_gait(p), b = test::make_gait(p), odd = odd_clip(p);
  const int hips = a.skeleton().find("Hips"), root = a.skeleton().find("joint_Root");
  const BodyRootVote v = vote_body_root({&a, &odd, &b});
  CHECK(v.body_root == hips);
  REQUIRE(v.per_clip.size() == 3);
  CHECK(v.per_clip[0] == hips);
  CHECK(v.per_clip[1] == root);
  CHECK(v.per_clip[2] == hips);
}

TEST_CASE("folding the top joint's motion into the body root keeps every world pose") {
  test::GaitParams p;
  p.frames = 60;
  const Motion before = odd_clip(p);
  Motion after = before;
  const int hips = before.skeleton().find("Hips"), root = before.skeleton().find("joint_Root");
  CHECK(fold_into_body_root(after, hips));
  CHECK(vote_body_root({&after}).body_root == hips);
  for (int f = 0; f < before.frame_count; f += 7) {
    const WorldPose x = forward_kinematics(before, f), y = forward_kinematics(after, f);
    for (int j = 0; j < before.joint_count(); ++j)
      if (j != root) CHECK((x.positions[j] - y.positions[j]).norm() < 1e-9);
    CHECK(after.translation(f, root) == before.skeleton().joints[root].offset);
  }
  Motion plain = test::make_gait(p);
  CHECK_FALSE(fold_into_body_root(plain, hips));  // joint_Root is already at rest
}

TEST_CASE("preprocessing keeps the majority's body root and folds the odd clip, with a note") {
  std::vector<SourceClip> clips;
  for (int i = 0; i < 4; ++i) {
    test::GaitParams p;
    p.swing_rad = 0.4 + 0.03 * i;
    clips.push_back({"walk_" + std::to_string(i), "", test::make_gait(p)});
  }
  test::GaitParams odd_params;
  odd_params.swing_rad = 0.4 + 0.03 * 3;
  clips.push_back({"odd", "", odd_clip(odd_params)});
  auto set = preprocess(clips, {});
  REQUIRE_MESSAGE(set.ok(), set.error());
  CHECK(set->skeleton.joints[set->body_root].name == "Hips");
  bool noted = false;
  for (const std::string& n : set->notes)
    noted |= n.rfind("odd:", 0) == 0 && n.find("joint_Root") != std::string::npos;
  CHECK(noted);
  // The odd clip prepares like its ordinary twin (walk_3 has the same parameters).
  CHECK(set->clips[4].warp == set->clips[3].warp);
  const WorldPose a = forward_kinematics(set->clips[3].motion, 10);
  const WorldPose b = forward_kinematics(set->clips[4].motion, 10);
  const int toe = set->skeleton.find("Toes_L");
  CHECK((a.positions[toe] - b.positions[toe]).norm() < 1e-6);
}
