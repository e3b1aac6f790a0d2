// The BVH reader: structure, values and FK on a hand-checked fixture, and tolerance of
// every quirk real exporters produce.
#include <doctest/doctest.h>

#include <cmath>

#include "bvh_small_fixture.h"
#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/motion/kinematics.h"
#include "test_support.h"

using namespace manimo;

namespace {

// A small file in the canonical form; the tolerance tests rewrite it in quirky forms and
// expect the very same motion.
const char* const kBase = manimo::test::kSmallBvh;

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  size_t pos = 0;
  while ((pos = s.find(from, pos)) != std::string::npos) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
  return s;
}

Motion parse_ok(const std::string& text) {
  auto r = parse_bvh(text, "t.bvh");
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->warnings.empty());
  return r->motion;
}

// The same joints, channels, offsets, frame time and FK positions as kBase.
void check_same_as_base(const std::string& text) {
  const Motion base = parse_ok(kBase);
  auto r = parse_bvh(text, "t.bvh");
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->warnings.empty());
  const Motion& m = r->motion;
  CHECK(skeleton_difference(m.skeleton(), base.skeleton()) == "");
  REQUIRE(m.joint_count() == base.joint_count());
  for (int j = 0; j < m.joint_count(); ++j) {
    CHECK(m.skeleton().joints[j].offset == base.skeleton().joints[j].offset);
    CHECK(m.skeleton().joints[j].has_end_site == base.skeleton().joints[j].has_end_site);
    CHECK(m.skeleton().joints[j].end_site_offset == base.skeleton().joints[j].end_site_offset);
  }
  CHECK(m.frame_time_s == base.frame_time_s);
  REQUIRE(m.frame_count == base.frame_count);
  const auto pa = joint_positions_all_frames(m);
  const auto pb = joint_positions_all_frames(base);
  for (size_t i = 0; i < pa.size(); ++i) CHECK((pa[i] - pb[i]).norm() < 1e-12);
}

void check_vec(const Eigen::Vector3d& v, double x, double y, double z) {
  CHECK(v.x() == doctest::Approx(x));
  CHECK(v.y() == doctest::Approx(y));
  CHECK(v.z() == doctest::Approx(z));
}

}  // namespace

TEST_CASE("chain.bvh: hierarchy, channels and FK positions computed by hand") {
  const auto r = read_bvh(test::fixture("chain.bvh"));
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->warnings.empty());
  const Motion& m = r->motion;
  REQUIRE(m.joint_count() == 4);
  const auto& j = m.skeleton().joints;
  CHECK(j[0].name == "hips");
  CHECK(j[1].name == "spine");
  CHECK(j[2].name == "head");
  CHECK(j[3].name == "leg");
  CHECK(j[0].parent == -1);
  CHECK(j[1].parent == 0);
  CHECK(j[2].parent == 1);
  CHECK(j[3].parent == 0);
  CHECK(j[0].channels.size() == 6);
  CHECK(j[3].channels ==
        std::vector<Channel>{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation});
  CHECK(!j[0].has_end_site);
  CHECK(j[2].has_end_site);
  CHECK(j[2].end_site_name == "");
  check_vec(j[3].offset, 3, -1, 0);
  check_vec(j[3].end_site_offset, 0, -8, 0);
  CHECK(m.frame_time_s == 0.0333333);
  REQUIRE(m.frame_count == 2);
  CHECK(m.skeleton().channel_count() == 15);

  // Joints without position channels keep their OFFSET as translation.
  check_vec(m.translation(1, 1), 0, 10, 0);
  check_vec(m.translation(1, 0), -1, 0, 0.5);

  // Frame 0: hips at (1,2,3); spine turned 90 degrees about Z.
  WorldPose p = forward_kinematics(m, 0);
  check_vec(p.positions[0], 1, 2, 3);
  check_vec(p.positions[1], 1, 12, 3);
  check_vec(p.positions[2], -4, 12, 3);  // Rz(90) (0,5,0) = (-5,0,0)
  check_vec(p.end_sites[2], -6, 12, 3);
  check_vec(p.positions[3], 4, 1, 3);
  check_vec(p.end_sites[3], 4, -7, 3);
  // Frame 1: hips turned 90 about Y, leg another 90 about Y.
  p = forward_kinematics(m, 1);
  check_vec(p.positions[1], -1, 10, 0.5);
  check_vec(p.positions[2], -1, 15, 0.5);
  check_vec(p.end_sites[2], -1, 17, 0.5);
  check_vec(p.positions[3], -1, -1, -2.5);  // Ry(90) (3,-1,0) = (0,-1,-3)
  check_vec(p.end_sites[3], -1, -9, -2.5);
}

TEST_CASE("rotation channels follow file order; missing rotation channels are identity") {
  const Motion m = parse_ok(
      "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
      " JOINT a\n {\n  OFFSET 1 0 0\n  CHANNELS 3 Xrotation Zrotation Yrotation\n"
      "  JOINT b\n  {\n   OFFSET 0 0 1\n   CHANNELS 0\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.5\n7 8 9 90 90 0\n");
  CHECK(m.rotation(0, 0).isApprox(Eigen::Quaterniond::Identity()));
  CHECK(m.rotation(0, 2).isApprox(Eigen::Quaterniond::Identity()));
  // Rx(90) * Rz(90): applied to (0,0,1): Rz keeps it, Rx(90) turns +Z into -Y.
  const WorldPose p = forward_kinematics(m, 0);
  check_vec(p.positions[0], 7, 8, 9);
  check_vec(p.positions[1], 8, 8, 9);
  check_vec(p.positions[2], 8, 7, 9);
}

TEST_CASE("position channels in any order and after the rotations") {
  const Motion m = parse_ok(
      "HIERARCHY\nROOT r\n{\n OFFSET 50 60 70\n"
      " CHANNELS 6 Yrotation Zposition Xrotation Xposition Zrotation Yposition\n"
      " End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n"
      "0 3 0 1 0 2\n");
  check_vec(m.translation(0, 0), 1, 2, 3);  // replaces the OFFSET
  check_vec(m.skeleton().joints[0].offset, 50, 60, 70);
}

TEST_CASE("Frames: 0 is a skeleton without motion") {
  auto r = parse_bvh(
      replace_all(kBase,
                  "Frames: 2\nFrame Time: 0.0333333\n1 2 3 0 0 0 90 0 0\n-1 0 0.5 0 0 90 0 45 0\n",
                  "Frames: 0\nFrame Time: 0.0333333\n"),
      "t.bvh");
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->warnings.empty());
  CHECK(r->motion.frame_count == 0);
  CHECK(r->motion.joint_count() == 2);
  CHECK(r->motion.rotations.empty());
}

TEST_CASE("tolerance: CRLF, lone CR, BOM, no final newline") {
  check_same_as_base(replace_all(kBase, "\n", "\r\n"));
  check_same_as_base(replace_all(kBase, "\n", "\r"));
  check_same_as_base("\xEF\xBB\xBF" + std::string(kBase));
  std::string no_newline = kBase;
  no_newline.pop_back();
  check_same_as_base(no_newline);
  check_same_as_base(replace_all(no_newline, "\n", "\r\n"));
}

TEST_CASE("tolerance: blank lines, tab and space runs, trailing spaces") {
  check_same_as_base(replace_all(kBase, "\n", "\n\n  \t\n"));
  check_same_as_base("\n\n" + replace_all(kBase, " ", " \t  "));
  check_same_as_base(replace_all(kBase, "\n", " \t \n"));
  check_same_as_base(replace_all(replace_all(kBase, "\t", "    "), "\n", "   \r\n"));
}

TEST_CASE("tolerance: keywords and channel names in any case") {
  std::string t = kBase;
  t = replace_all(t, "HIERARCHY", "hierarchy");
  t = replace_all(t, "ROOT", "Root");
  t = replace_all(t, "OFFSET", "offset");
  t = replace_all(t, "CHANNELS", "Channels");
  t = replace_all(t, "JOINT", "joint");
  t = replace_all(t, "End Site", "END SITE");
  t = replace_all(t, "MOTION", "Motion");
  t = replace_all(t, "Frames:", "FRAMES:");
  t = replace_all(t, "Frame Time:", "frame time:");
  t = replace_all(t, "Xrotation", "XROTATION");
  t = replace_all(t, "Yposition", "yposition");
  check_same_as_base(t);
  check_same_as_base(replace_all(kBase, "End Site", "End site"));
}

TEST_CASE("tolerance: a named End Site keeps its name") {
  const Motion m = parse_ok(replace_all(kBase, "End Site\n", "End Site spine_end tip\n"));
  CHECK(m.skeleton().joints[1].has_end_site);
  CHECK(m.skeleton().joints[1].end_site_name == "spine_end tip");
  check_same_as_base(replace_all(kBase, "End Site\n", "End Site spine_end\n"));
}

TEST_CASE("tolerance: joint names with spaces, colons and dots are the rest of the line") {
  const Motion m = parse_ok(replace_all(replace_all(kBase, "ROOT hips", "ROOT mixamorig:Hips"),
                                        "JOINT spine", "JOINT  Spine Lower.001  \t"));
  CHECK(m.skeleton().joints[0].name == "mixamorig:Hips");
  CHECK(m.skeleton().joints[1].name == "Spine Lower.001");
  CHECK(m.skeleton().find("Spine Lower.001") == 1);
}

TEST_CASE("tolerance: an opening brace on the joint's line") {
  check_same_as_base(replace_all(replace_all(kBase, "ROOT hips\n{", "ROOT hips {"),
                                 "JOINT spine\n\t{", "JOINT spine\t{"));
  check_same_as_base(replace_all(kBase, "End Site\n\t\t{", "End Site {"));
}

TEST_CASE("tolerance: scientific notation with e or E and a leading plus") {
  check_same_as_base(
      replace_all(replace_all(replace_all(kBase, "OFFSET 0 10 0", "OFFSET 0e0 1E1 -0.0"),
                              "-1 0 0.5 0 0 90 0 45 0", "-1e0 0 5E-1 0 0 9.0e+01 +0 4.5E1 0"),
                  "0.0333333", "3.33333E-2"));
  const Motion m = parse_ok(replace_all(kBase, "1 2 3 0 0 0", "1.5e-3 2 3 0 0 0"));
  CHECK(m.translation(0, 0).x() == 1.5e-3);
}

TEST_CASE("tolerance: spacing variants of Frames: and Frame Time:") {
  for (const char* header :
       {"Frames: 2\nFrame Time: 0.0333333\n", "Frames:2\nFrame Time:0.0333333\n",
        "Frames :  2\nFrame   Time :\t0.0333333\n", "Frames:\t2  \nFrame Time:\t0.0333333 \n",
        "frames 2\nFrameTime: 0.0333333\n", "Frames:  2\n\nFrame Time :0.0333333\n\n"}) {
    CAPTURE(header);
    check_same_as_base(replace_all(kBase, "Frames: 2\nFrame Time: 0.0333333\n", header));
  }
}

TEST_CASE("a frame count that differs from the frame lines: load the complete frames, warn") {
  SUBCASE("more lines than declared") {
    auto r = parse_bvh(replace_all(kBase, "Frames: 2", "Frames: 1"), "t.bvh");
    REQUIRE(r.ok());
    CHECK(r->motion.frame_count == 2);
    REQUIRE(r->warnings.size() == 1);
    CHECK(r->warnings[0] == "t.bvh:17: Frames: says 1 but 2 frame lines follow; loaded 2");
  }
  SUBCASE("fewer lines than declared") {
    auto r = parse_bvh(replace_all(kBase, "Frames: 2", "Frames: 5"), "t.bvh");
    REQUIRE(r.ok());
    CHECK(r->motion.frame_count == 2);
    REQUIRE(r->warnings.size() == 1);
    CHECK(r->warnings[0] == "t.bvh:17: Frames: says 5 but 2 frame lines follow; loaded 2");
  }
  SUBCASE("a cut-off last line") {
    auto r = parse_bvh(replace_all(kBase, "0 0 90 0 45 0\n", "0 0 90"), "t.bvh");
    REQUIRE(r.ok());
    CHECK(r->motion.frame_count == 1);
    REQUIRE(r->warnings.size() == 1);
    CHECK(r->warnings[0] ==
          "t.bvh:20: last frame line is incomplete (6 of 9 values); loaded the 1 complete frames "
          "of 2 declared");
  }
  SUBCASE("Frames: 0 followed by frame lines") {
    auto r = parse_bvh(replace_all(kBase, "Frames: 2", "Frames: 0"), "t.bvh");
    REQUIRE(r.ok());
    CHECK(r->motion.frame_count == 2);
    REQUIRE(r->warnings.size() == 1);
    CHECK(r->warnings[0] == "t.bvh:17: Frames: says 0 but 2 frame lines follow; loaded 2");
  }
}

TEST_CASE("read_bvh reads a file from disk") {
  const std::string dir = test::temp_dir("bvh-read");
  const std::string path = dir + "/clip.bvh";
  REQUIRE(write_file_atomically(path, kBase).ok());
  const auto r = read_bvh(path);
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->motion.frame_count == 2);
  CHECK(r->motion.skeleton().joints[1].name == "spine");
}

TEST_CASE("tolerance: braces written against their neighbours, EndSite in one word") {
  check_same_as_base(replace_all(replace_all(kBase, "ROOT hips\n{\n\tOFFSET", "ROOT hips{OFFSET"),
                                 "OFFSET 0 2 0\n\t\t}\n\t}\n}\n", "OFFSET 0 2 0}}}\n"));
  check_same_as_base(replace_all(kBase, "End Site\n", "EndSite\n"));
  check_same_as_base(replace_all(kBase, "JOINT spine\n\t{", "JOINT spine{"));
}

TEST_CASE("a root with rotation channels only, and a joint with position channels only") {
  const Motion m = parse_ok(
      "HIERARCHY\nROOT r\n{\n OFFSET 0 5 0\n CHANNELS 3 Yrotation Xrotation Zrotation\n"
      " JOINT slider\n {\n  OFFSET 1 0 0\n  CHANNELS 3 Zposition Yposition Xposition\n"
      "  End Site\n  {\n   OFFSET 0 0 1\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.04\n"
      "90 0 0 3 2 1\n");
  const WorldPose p = forward_kinematics(m, 0);
  check_vec(p.positions[0], 0, 5, 0);       // OFFSET is the root's translation
  check_vec(m.translation(0, 1), 1, 2, 3);  // position channels in Z, Y, X order
  check_vec(p.positions[1], 3, 7, -1);      // Ry(90) (1,2,3) = (3,2,-1)
  check_vec(p.end_sites[1], 4, 7, -1);      // Ry(90) (0,0,1) = (1,0,0)
  CHECK(m.rotation(0, 1).isApprox(Eigen::Quaterniond::Identity()));
}

TEST_CASE("many joints read quickly (no quadratic name lookup)") {
  std::string text = "HIERARCHY\nROOT root\n{\n OFFSET 0 0 0\n CHANNELS 0\n";
  for (int i = 0; i < 20000; ++i)
    text += " JOINT j" + std::to_string(i) + "\n {\n  OFFSET 0 1 0\n  CHANNELS 0\n }\n";
  text += "}\nMOTION\nFrames: 0\nFrame Time: 0.1\n";
  const Motion m = parse_ok(text);
  CHECK(m.joint_count() == 20001);
  CHECK(m.skeleton().joints[20000].name == "j19999");
  CHECK(format_bvh(parse_ok(format_bvh(m))) == format_bvh(m));
}

TEST_CASE("read_bvh_clip refuses a skeleton without motion") {
  const std::string dir = test::temp_dir("bvh-clip");
  const std::string path = dir + "/skeleton.bvh";
  REQUIRE(write_file_atomically(
              path,
              replace_all(
                  kBase,
                  "Frames: 2\nFrame Time: 0.0333333\n1 2 3 0 0 0 90 0 0\n-1 0 0.5 0 0 90 0 45 0\n",
                  "Frames: 0\nFrame Time: 0.0333333\n"))
              .ok());
  CHECK(read_bvh(path).ok());
  const auto r = read_bvh_clip(path);
  REQUIRE(!r.ok());
  CHECK(r.error() ==
        path + ":17: no frames (Frames: 0); a skeleton without motion cannot be used here");
  REQUIRE(write_file_atomically(path, kBase).ok());
  CHECK(read_bvh_clip(path).ok());
}

TEST_CASE("a skeleton without any channels has the declared number of rest frames") {
  const Motion m = parse_ok(
      "HIERARCHY\nROOT r\n{\n OFFSET 1 2 3\n CHANNELS 0\n}\nMOTION\nFrames: 3\nFrame Time: 0.1\n");
  CHECK(m.frame_count == 3);
  CHECK(m.translation(2, 0) == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE(
    "quirks.bvh: BOM, CRLF, no final newline, lower-case keywords, odd spacing, named End Site") {
  const auto r = read_bvh(test::fixture("quirks.bvh"));
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->warnings.empty());
  const Motion& m = r->motion;
  REQUIRE(m.joint_count() == 2);
  CHECK(m.skeleton().joints[0].name == "mixamorig:Hips");
  CHECK(m.skeleton().joints[1].name == "Left Up.Leg 01");
  CHECK(m.skeleton().joints[0].channels ==
        std::vector<Channel>{Channel::Xposition, Channel::Yposition, Channel::Zposition,
                             Channel::Zrotation, Channel::Yrotation, Channel::Xrotation});
  check_vec(m.skeleton().joints[1].offset, 10, -45, 0);
  CHECK(m.skeleton().joints[1].end_site_name == "Left Toe End");
  check_vec(m.skeleton().joints[1].end_site_offset, 0, -45, 5);
  CHECK(m.frame_time_s == 1.0 / 120.0);
  REQUIRE(m.frame_count == 3);
  // Frame 2: root turned 90 about Y, the leg -90 about Y.
  WorldPose p = forward_kinematics(m, 1);
  check_vec(p.positions[0], 1.5, 90, -2);
  check_vec(p.positions[1], 1.5, 45, -12);  // Ry(90) (10,-45,0) = (0,-45,-10)
  check_vec(p.end_sites[1], 1.5, 0, -7);
  // Frame 3: root turned 180 about Y, the leg 45 about Z.
  p = forward_kinematics(m, 2);
  check_vec(p.positions[1], -7, 45, -4);
  const double s = 45 * std::sqrt(0.5);
  check_vec(p.end_sites[1], -7 - s, 45 - s, -9);  // Ry(180) Rz(45) (0,-45,5)
}
