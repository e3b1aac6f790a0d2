// The CPU side of the skeleton view: unit meshes and the instances built from poses.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "render/instances.h"
#include "render/mesh.h"
#include "render/trail.h"

using namespace manimo::render;

namespace {
Eigen::Vector3f vertex(const UnitMesh& m, int i) {
  return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]};
}

// Every triangle's normal (by its counter-clockwise winding) points away from `centre_of`.
template <class Centre>
void check_outward(const UnitMesh& m, Centre centre_of) {
  REQUIRE(m.indices.size() % 3 == 0);
  int degenerate = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3f a = vertex(m, m.indices[t]), b = vertex(m, m.indices[t + 1]),
                          c = vertex(m, m.indices[t + 2]);
    const Eigen::Vector3f n = (b - a).cross(c - a);
    if (n.norm() < 1e-7f) {
      ++degenerate;
      continue;
    }
    const Eigen::Vector3f mid = (a + b + c) / 3;
    CHECK(n.dot(mid - centre_of(mid)) > 0);
  }
  CHECK(degenerate == 0);
}

// Hips (free root) -> Chest 50 up -> Head 20 up with an End Site 10 above; LeftLeg 80 down.
SkeletonPose small_body() {
  SkeletonPose s;
  s.joint_positions = {{0, 90, 0}, {0, 140, 0}, {0, 160, 0}, {0, 10, 0}};
  s.parents = {-1, 0, 1, 0};
  s.end_sites = {{0, 90, 0}, {0, 140, 0}, {0, 170, 0}, {0, 10, 0}};
  s.color = {0.5f, 0.25f, 1.0f, 1.0f};
  return s;
}
}  // namespace

TEST_CASE("the unit sphere has unit vertices and outward triangles") {
  const UnitMesh s = make_unit_sphere(10, 6);
  CHECK(s.vertex_count() == 11 * 7);
  for (int i = 0; i < s.vertex_count(); ++i)
    CHECK(vertex(s, i).norm() == doctest::Approx(1).epsilon(1e-5));
  // Caps have one triangle per slice, other stacks two.
  CHECK(s.indices.size() == size_t(3 * (2 * 10 + 2 * 10 * 4)));
  check_outward(s, [](const Eigen::Vector3f&) { return Eigen::Vector3f::Zero(); });
}

TEST_CASE("the unit cylinder spans y 0..1 at radius 1 with outward triangles") {
  const UnitMesh c = make_unit_cylinder(12);
  CHECK(c.indices.size() == size_t(12 * 6));
  for (int i = 0; i < c.vertex_count(); ++i) {
    const Eigen::Vector3f v = vertex(c, i);
    CHECK(std::hypot(v.x(), v.z()) == doctest::Approx(1).epsilon(1e-5));
    CHECK((v.y() == 0.0f || v.y() == 1.0f));
  }
  check_outward(c, [](const Eigen::Vector3f& p) { return Eigen::Vector3f(0, p.y(), 0); });
}

TEST_CASE("character scale comes from bone lengths, not the pose") {
  SkeletonPose s = small_body();
  // Bones: 50 + 20 + 80 + End Site 10 = 160.
  CHECK(character_scale(s) == doctest::Approx(160 / 2.3));
  // Folding the leg up changes the pose's height but not its bone lengths.
  s.joint_positions[3] = {0, 90, 80};
  s.end_sites[3] = s.joint_positions[3];
  CHECK(character_scale(s) == doctest::Approx(160 / 2.3));
  CHECK(character_scale(SkeletonPose{}) == 1.0f);
}

TEST_CASE("one tapered cylinder per bone and one sphere per joint a bone meets") {
  const SkeletonPose s = small_body();
  const float scale = 170;
  std::vector<MeshInstance> bones, joints;
  append_skeleton_instances(s, scale, bones, joints);
  REQUIRE(bones.size() == 4);  // Hips-Chest, Chest-Head, Hips-Leg, Head-End Site
  // 4 joints with bones plus the End Site's own cap.
  CHECK(joints.size() == 5);
  // Hips -> Chest: starts at Hips, ends at Chest, thicker at the parent end, radius in range.
  const MeshInstance& b = bones[0];
  CHECK(b.p0[1] == 90);
  CHECK(b.p1[1] == 140);
  // A limb (Hips -> Chest -> Head -> End Site ends free): the limb radius, tapering.
  CHECK(b.p0[3] == doctest::Approx(0.018f * scale));
  CHECK(b.p1[3] < b.p0[3]);
  CHECK(bones[1].p0[3] == doctest::Approx(b.p1[3]));  // Chest -> Head goes on at that width
  CHECK(b.color[0] == 0.5f);
  CHECK(b.color[3] == 1.0f);
  // Each joint sphere covers the widest bone end at that joint.
  for (const MeshInstance& j : joints) {
    const Eigen::Vector3f c(j.p0[0], j.p0[1], j.p0[2]);
    for (const MeshInstance& bone : bones) {
      if ((Eigen::Vector3f(bone.p0[0], bone.p0[1], bone.p0[2]) - c).norm() < 1e-4f)
        CHECK(j.p0[3] >= bone.p0[3]);
      if ((Eigen::Vector3f(bone.p1[0], bone.p1[1], bone.p1[2]) - c).norm() < 1e-4f)
        CHECK(j.p0[3] >= bone.p1[3]);
    }
  }
}

TEST_CASE("no bone to a free joint, none of zero length, nothing for a lone joint") {
  SkeletonPose s;
  s.joint_positions = {{0, 0, 0}, {0, 90, 0}, {0, 90, 0}, {0, 140, 0}};
  s.parents = {-1, -1, 1, 2};  // ground root, free Hips, a zero-length joint, Chest
  std::vector<MeshInstance> bones, joints;
  append_skeleton_instances(s, 170, bones, joints);
  REQUIRE(bones.size() == 1);
  CHECK(bones[0].p0[1] == 90);
  CHECK(bones[0].p1[1] == 140);
  CHECK(joints.size() == 2);  // the ground root and the zero-length joint get no sphere
}

TEST_CASE(
    "a trail becomes one vertex per point with its colour; fewer than 2 points draw nothing") {
  Trail t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {1, 2, 3}};
  t.color = {1, 0, 0, 0.5f};
  std::vector<TrailVertex> v;
  CHECK(append_trail_vertices(t, v) == 3);
  REQUIRE(v.size() == 3);
  CHECK(v[2].x == 1);
  CHECK(v[2].y == 2);
  CHECK(v[2].z == 3);
  CHECK(v[2].r == 1);
  CHECK(v[2].a == 0.5f);
  Trail single;
  single.points = {{5, 5, 5}};
  CHECK(append_trail_vertices(single, v) == 0);
  CHECK(v.size() == 3);
}

TEST_CASE("shadows are darkest and tightest where the body touches the ground") {
  SkeletonPose s;
  s.joint_positions = {{0, 0, 0}, {0, 150, 0}};
  s.parents = {-1, 0};
  std::vector<BlobInstance> blobs;
  append_shadow_blobs(s, 170, 0, blobs);
  REQUIRE(blobs.size() >= 2);
  const BlobInstance* low = &blobs[0];
  const BlobInstance* high = &blobs[0];
  for (const BlobInstance& b : blobs) {
    if (b.radius < low->radius) low = &b;
    if (b.radius > high->radius) high = &b;
  }
  CHECK(low->strength == doctest::Approx(0.65f));  // on the ground
  CHECK(high->strength < low->strength);
  CHECK(high->radius > low->radius);
  for (const BlobInstance& b : blobs) {
    CHECK(b.x == 0);
    CHECK(b.z == 0);
  }
}

TEST_CASE("a head joint with a zero-length End Site is drawn as a head past the neck") {
  // Neck -> Head (10 up), the Head's End Site at the joint itself, as the Bandai clips have.
  manimo::Skeleton sk;
  sk.joints.push_back({"Neck", -1, {0, 150, 0}, {}, false, "", {}});
  sk.joints.push_back({"Head", 0, {0, 10, 0}, {}, true, "", {0, 0, 0}});
  manimo::WorldPose wp;
  wp.positions = {{0, 150, 0}, {0, 160, 0}};
  wp.end_sites = wp.positions;
  const SkeletonPose bare = make_skeleton_pose(sk, wp, {1, 1, 1, 1}, false, {});
  REQUIRE(bare.heads == std::vector<int>{1});
  std::vector<MeshInstance> bones, joints;
  const float scale = 170;
  append_skeleton_instances(bare, scale, bones, joints);
  REQUIRE(bones.size() == 1);  // Neck-Head only: the End Site has no length
  bool head = false;
  for (const MeshInstance& j : joints)
    if (j.p0[3] == doctest::Approx(0.045f * scale)) {
      head = true;
      CHECK(j.p0[0] == 0);
      CHECK(j.p0[1] == doctest::Approx(160 + 0.8 * 0.045 * scale));  // past the joint, upwards
    }
  CHECK(head);
  // A head with a real End Site bone (the demo skeleton) is drawn as that bone: no sphere.
  sk.joints[1].end_site_offset = {0, 12, 0};
  wp.end_sites[1] = {0, 172, 0};
  CHECK(make_skeleton_pose(sk, wp, {1, 1, 1, 1}, false, {}).heads.empty());
}

namespace {
// A skeleton shaped like the Bandai clips' (rounded bone lengths, cm, standing): Hips
// branches into the spine and two legs, Chest into the neck and two arms; a short
// clavicle (Shoulder) and hip offset (UpperLeg) start the limbs, Head and Hands end at
// the joint (zero-length End Sites).
struct Body {
  SkeletonPose pose;
  std::vector<std::string> names;
  int add(const std::string& name, int parent, Eigen::Vector3d offset) {
    const Eigen::Vector3d at =
        parent < 0 ? offset : pose.joint_positions[static_cast<size_t>(parent)] + offset;
    pose.joint_positions.push_back(at);
    pose.end_sites.push_back(at);
    pose.parents.push_back(parent);
    names.push_back(name);
    return static_cast<int>(names.size()) - 1;
  }
};

Body bandai_like_body() {
  Body b;
  const int hips = b.add("Hips", -1, {0, 92, 0});
  const int spine = b.add("Spine", hips, {0, 16, 0});
  const int chest = b.add("Chest", spine, {0, 9, 0});
  const int neck = b.add("Neck", chest, {0, 16, 0});
  b.add("Head", neck, {0, 6.5, 0});
  for (int side : {1, -1}) {
    const std::string s = side > 0 ? "_L" : "_R";
    const int shoulder = b.add("Shoulder" + s, chest, {side * 5.0, 13, 0});
    const int upper = b.add("UpperArm" + s, shoulder, {side * 5.0, 0, 0});
    const int lower = b.add("LowerArm" + s, upper, {side * 24.0, 0, 0});
    b.add("Hand" + s, lower, {side * 22.0, 0, 0});
    const int leg = b.add("UpperLeg" + s, hips, {side * 6.5, -2, 0});
    const int knee = b.add("LowerLeg" + s, leg, {0, -39, 0});
    const int foot = b.add("Foot" + s, knee, {0, -41, 0});
    b.add("Toes" + s, foot, {0, -3, 11});
  }
  b.pose.color = {1, 0.5f, 0.2f, 1};
  return b;
}

// The radius at each end of the bone that ends at joint `to`.
std::pair<float, float> bone_radii(const Body& b, const std::vector<MeshInstance>& bones,
                                   const std::string& to) {
  const size_t j = std::find(b.names.begin(), b.names.end(), to) - b.names.begin();
  REQUIRE(j < b.names.size());
  const Eigen::Vector3d& p = b.pose.joint_positions[j];
  for (const MeshInstance& m : bones)
    if ((Eigen::Vector3d(m.p1[0], m.p1[1], m.p1[2]) - p).norm() < 1e-4) return {m.p0[3], m.p1[3]};
  FAIL("no bone ends at " << to);
  return {0, 0};
}
}  // namespace

TEST_CASE("arms and legs keep one thickness along them: no step at a joint, left as right") {
  const Body body = bandai_like_body();
  const float scale = character_scale(body.pose);
  std::vector<MeshInstance> bones, joints;
  append_skeleton_instances(body.pose, scale, bones, joints);
  const std::vector<std::vector<std::string>> limbs = {
      {"Shoulder_L", "UpperArm_L", "LowerArm_L", "Hand_L"},
      {"Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R"},
      {"UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L"},
      {"UpperLeg_R", "LowerLeg_R", "Foot_R", "Toes_R"},
      {"Neck", "Head"}};
  float thickest_arm = 0, thickest_leg = 0;
  for (const std::vector<std::string>& limb : limbs) {
    CAPTURE(limb[0]);
    float thickest = 0, thinnest = 1e9f;
    for (size_t i = 0; i < limb.size(); ++i) {
      const auto [from, to] = bone_radii(body, bones, limb[i]);
      thickest = std::max(thickest, from), thinnest = std::min(thinnest, to);
      CHECK(to <= from);  // tapering toward the hand or foot
      // The next bone starts as wide as this one ends: no step at the elbow or knee.
      if (i + 1 < limb.size())
        CHECK(bone_radii(body, bones, limb[i + 1]).first == doctest::Approx(to));
    }
    // No needle: a short first bone (clavicle, hip offset) is as thick as the rest.
    CHECK(thinnest >= 0.6f * thickest);
    float& of_kind = limb[0].rfind("Shoulder", 0) == 0 ? thickest_arm : thickest_leg;
    of_kind = std::max(of_kind, thickest);
  }
  // Arms as thick as legs where they start; left and right alike.
  CHECK(thickest_arm == doctest::Approx(thickest_leg));
  CHECK(bone_radii(body, bones, "LowerLeg_L").first ==
        doctest::Approx(bone_radii(body, bones, "LowerLeg_R").first));
  // The torso (Hips -> Spine -> Chest, between two branches) is thicker than the limbs.
  CHECK(bone_radii(body, bones, "Chest").first > thickest_leg);
}
