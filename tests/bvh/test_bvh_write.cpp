// The BVH writer: golden output, preserved hierarchy, continuous Euler angles, exact
// frame time and atomic files.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotation.h"
#include "test_support.h"

using namespace manimo;

namespace {

// Motions share an immutable skeleton: edit a copy and give it back.
template <class Edit>
void edit_skeleton(Motion& m, Edit edit) {
  Skeleton s = m.skeleton();
  edit(s);
  m.set_skeleton(std::move(s));
}

Motion read_ok(const std::string& text) {
  auto r = parse_bvh(text, "t.bvh");
  REQUIRE_MESSAGE(r.ok(), r.error());
  CHECK(r->warnings.empty());
  return r->motion;
}

// The numbers of every frame line of a BVH text (everything after "Frame Time:").
std::vector<std::vector<double>> frame_values(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text.substr(text.find("Frame Time:")));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<double> row;
    double v;
    while (ls >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

// One root joint with 3 rotation channels, frame by frame the given rotations.
Motion single_joint_motion(const std::vector<Eigen::Quaterniond>& rotations) {
  Skeleton s;
  Joint root;
  root.name = "root";
  root.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  root.has_end_site = true;
  root.end_site_offset = {0, 10, 0};
  s.joints.push_back(root);
  Motion m = make_rest_motion(s, static_cast<int>(rotations.size()), 1.0 / 30.0);
  for (size_t f = 0; f < rotations.size(); ++f) m.rotation(static_cast<int>(f), 0) = rotations[f];
  return m;
}

}  // namespace

TEST_CASE("golden: chain.bvh is written back byte for byte") {
  const auto text = read_file(test::fixture("chain.bvh"));
  REQUIRE(text.ok());
  CHECK(format_bvh(read_ok(*text)) == *text);
}

TEST_CASE("names with spaces, named End Sites, channel order and offsets survive") {
  const std::string src =
      "HIERARCHY\nROOT mixamorig:Hips\n{\n\tOFFSET 0.5 93.3139 -2.00062\n"
      "\tCHANNELS 6 Zrotation Yposition Xrotation Xposition Yrotation Zposition\n"
      "\tJOINT Left Up.Leg 01\n\t{\n\t\tOFFSET 1e-3 -40 0\n\t\tCHANNELS 3 Yrotation Xrotation "
      "Zrotation\n"
      "\t\tEnd Site Left Toe End\n\t\t{\n\t\t\tOFFSET 0 0 12.5\n\t\t}\n\t}\n"
      "\tJOINT fixed\n\t{\n\t\tOFFSET 1 2 3\n\t\tCHANNELS 0\n\t}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.0083333333\n"
      "10 1 20 2 30 3 -40 50 -60\n";
  const Motion a = read_ok(src);
  const std::string out = format_bvh(a);
  CHECK(out.find("ROOT mixamorig:Hips\n") != std::string::npos);
  CHECK(out.find("JOINT Left Up.Leg 01\n") != std::string::npos);
  CHECK(out.find("End Site Left Toe End\n") != std::string::npos);
  CHECK(out.find("CHANNELS 6 Zrotation Yposition Xrotation Xposition Yrotation Zposition\n") !=
        std::string::npos);
  CHECK(out.find("OFFSET 0.5 93.3139 -2.00062\n") != std::string::npos);
  CHECK(out.find("OFFSET 0.001 -40 0\n") != std::string::npos);
  CHECK(out.find("CHANNELS 0\n") != std::string::npos);
  CHECK(out.find("Frame Time: 0.0083333333\n") != std::string::npos);
  // The angles are unambiguous (|middle| < 90), so the frame line comes back as written.
  const auto rows = frame_values(out);
  REQUIRE(rows.size() == 1);
  const std::vector<double> expected = {10, 1, 20, 2, 30, 3, -40, 50, -60};
  REQUIRE(rows[0].size() == expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    CHECK(rows[0][i] == doctest::Approx(expected[i]).epsilon(1e-12));
  const Motion b = read_ok(out);
  CHECK(skeleton_difference(a.skeleton(), b.skeleton()) == "");
  CHECK(b.skeleton().joints[1].end_site_name == "Left Toe End");
  CHECK(b.skeleton().joints[2].offset == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("frame times survive exactly (not %.6f)") {
  for (double dt : {1.0 / 30.0, 1.0 / 60.0, 1.0 / 120.0, 0.0333333, 1.0 / 24.0}) {
    Motion m = single_joint_motion({Eigen::Quaterniond::Identity()});
    m.frame_time_s = dt;
    CHECK(read_ok(format_bvh(m)).frame_time_s == dt);
  }
}

TEST_CASE("Euler angles are continuous: a rotation turning two full turns has no jumps") {
  std::vector<Eigen::Quaterniond> rotations;
  for (int f = 0; f <= 72; ++f)  // about Y (the last channel) by 10 degrees a frame
    rotations.push_back(euler_to_quat({2, 0, 1}, {5.0, 20.0, 10.0 * f}));
  const Motion m = single_joint_motion(rotations);
  const std::string text = format_bvh(m);
  const auto rows = frame_values(text);
  REQUIRE(rows.size() == 73);
  for (int f = 0; f <= 72; ++f) {
    CHECK(rows[f][0] == doctest::Approx(5.0));
    CHECK(rows[f][1] == doctest::Approx(20.0));
    CHECK(rows[f][2] == doctest::Approx(10.0 * f));  // 720 at the end, not 0
  }
  // And the file means the same rotations.
  const Motion back = read_ok(text);
  for (int f = 0; f <= 72; ++f) CHECK(back.rotation(f, 0).angularDistance(rotations[f]) < 1e-12);
}

TEST_CASE("Euler angles are continuous across the +-180 seam and near gimbal lock") {
  std::vector<Eigen::Quaterniond> rotations;
  // Heading about Y crossing 180 (like Bandai's -Z walks), pitch passing through 90.
  for (int f = 0; f <= 40; ++f) {
    const double yaw = 160.0 + 1.0 * f, pitch = 70.0 + 1.0 * f;
    rotations.push_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw * M_PI / 180, Eigen::Vector3d::UnitY())) *
        Eigen::Quaterniond(Eigen::AngleAxisd(pitch * M_PI / 180, Eigen::Vector3d::UnitX())));
  }
  const Motion m = single_joint_motion(rotations);
  const std::string text = format_bvh(m);
  const auto rows = frame_values(text);
  REQUIRE(rows.size() == 41);
  for (int f = 1; f <= 40; ++f)
    for (int c = 0; c < 3; ++c) {
      CAPTURE(f);
      CAPTURE(c);
      CHECK(std::abs(rows[f][c] - rows[f - 1][c]) < 10.0);  // no 180/360 jumps
    }
  const Motion back = read_ok(text);
  for (int f = 0; f <= 40; ++f) CHECK(back.rotation(f, 0).angularDistance(rotations[f]) < 1e-9);
}

TEST_CASE("the first frame is chosen nearest to zero angles") {
  const Motion m = single_joint_motion({euler_to_quat({2, 0, 1}, {0, 0, 350})});
  const auto rows = frame_values(format_bvh(m));
  CHECK(rows[0][2] == doctest::Approx(-10.0));
}

TEST_CASE("position channels come from the motion's translations") {
  const auto text = read_file(test::fixture("chain.bvh"));
  REQUIRE(text.ok());
  Motion m = read_ok(*text);
  m.translation(1, 0) = {7.25, -3.5, 1e-7};
  const auto rows = frame_values(format_bvh(m));
  CHECK(rows[1][0] == 7.25);
  CHECK(rows[1][1] == -3.5);
  CHECK(rows[1][2] == 1e-7);
}

TEST_CASE("a skeleton without motion writes Frames: 0 and reads back") {
  const auto text = read_file(test::fixture("chain.bvh"));
  REQUIRE(text.ok());
  Motion m = read_ok(*text);
  m.frame_count = 0;
  m.rotations.clear();
  m.translations.clear();
  const std::string out = format_bvh(m);
  CHECK(out.substr(out.find("MOTION")) == "MOTION\nFrames: 0\nFrame Time: 0.0333333\n");
  const Motion b = read_ok(out);
  CHECK(b.frame_count == 0);
  CHECK(b.joint_count() == 4);
}

TEST_CASE("write_bvh writes atomically and reports failures in one line") {
  const std::string dir = test::temp_dir("bvh-write");
  const auto text = read_file(test::fixture("chain.bvh"));
  REQUIRE(text.ok());
  const Motion m = read_ok(*text);
  const std::string path = dir + "/out.bvh";
  REQUIRE(write_file_atomically(path, "old contents").ok());
  const Status s = write_bvh(path, m);
  REQUIRE_MESSAGE(s.ok(), s.error());
  const auto back = read_file(path);
  REQUIRE(back.ok());
  CHECK(*back == *text);
  // No temporary file left beside it.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  CHECK(entries == 1);
  const Status bad = write_bvh(dir + "/no/such/dir/out.bvh", m);
  REQUIRE(!bad.ok());
  CHECK(bad.error().find(dir + "/no/such/dir/out.bvh: cannot create a temporary file") == 0);
  CHECK(bad.error().find('\n') == std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("write_bvh refuses, in one line, a motion the file cannot represent") {
  const auto text = read_file(test::fixture("chain.bvh"));
  REQUIRE(text.ok());
  const Motion good = read_ok(*text);
  CHECK(validate_bvh_motion(good).ok());
  const std::string dir = test::temp_dir("bvh-write-refuse");
  const std::string path = dir + "/out.bvh";
  auto refused = [&](const Motion& m) {
    const Status s = write_bvh(path, m);
    REQUIRE(!s.ok());
    CHECK(!std::filesystem::exists(path));
    return s.error();
  };
  Motion m = good;
  m.rotation(1, 2).coeffs() << NAN, 0, 0, 1;
  CHECK(refused(m) ==
        path + ": cannot write: the rotation of joint 'head' in frame 2 is not a unit quaternion");
  m = good;
  m.translation(0, 0).x() = INFINITY;
  CHECK(refused(m) ==
        path + ": cannot write: the translation of joint 'hips' in frame 1 is not finite");
  m = good;
  m.translation(1, 3) += Eigen::Vector3d(0, 0.5, 0);
  CHECK(refused(m) ==
        path +
            ": cannot write: the translation of joint 'leg' in frame 2 differs from its "
            "OFFSET but the joint has no position channels");
  m = good;
  edit_skeleton(m, [](Skeleton& s) { s.joints[3].channels.clear(); });
  CHECK(refused(m) ==
        path +
            ": cannot write: the rotation of joint 'leg' in frame 2 cannot be written: "
            "the joint has no rotation channels");
  m = good;
  m.frame_time_s = 0;
  CHECK(refused(m) == path + ": cannot write: the frame time is not a positive number of seconds");
  m = good;
  m.frame_time_s = 1e308;  // would be written, and read back as "fps 0, duration null"
  CHECK(refused(m) ==
        path + ": cannot write: the frame time 1e+308 s is out of range (1e-05 to 10 seconds)");
  m = good;
  m.rotations.pop_back();
  CHECK(refused(m) ==
        path + ": cannot write: the motion's arrays do not match its frame and joint counts");
  m = good;
  edit_skeleton(m, [](Skeleton& s) { s.joints[1].name = "spine\n"; });
  CHECK(refused(m) == path + ": cannot write: joint 1 has a name that cannot be written: 'spine?'");
  m = good;
  edit_skeleton(m, [](Skeleton& s) { s.joints[3].parent = 3; });
  CHECK(refused(m) == path + ": cannot write: joint 'leg' does not come after its parent");
  m = good;
  edit_skeleton(m, [](Skeleton& s) { s.joints[2].channels.pop_back(); });
  CHECK(refused(m) == path + ": cannot write: joint 'head' has a channel layout BVH cannot hold");
  std::filesystem::remove_all(dir);
}

TEST_CASE("numbers: few digits where they suffice, within 1e-12 everywhere") {
  Skeleton s;
  Joint root;
  root.name = "root";
  root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
  s.joints.push_back(root);
  const std::vector<double> values = {1.0 / 3.0, 123456.789, -0.0,     4.7e-23,          1e-9,
                                      93.3139,   2.0 / 3e5,  -1e7 / 3, 0.618737000000001};
  Motion m = make_rest_motion(s, static_cast<int>(values.size() / 3), 1.0 / 30.0);
  for (size_t i = 0; i < values.size(); ++i)
    m.translation(static_cast<int>(i / 3), 0)[i % 3] = values[i];
  const std::string text = format_bvh(m);
  CHECK(text.substr(text.find("Frame Time:")) ==
        "Frame Time: 0.03333333333333333\n"
        "0.333333333333 123456.789 0\n"
        "0 1e-09 93.3139\n"
        "6.66666667e-06 -3333333.33333333 0.618737\n");  // 12 digits were 3.3e-6 off
  const auto rows = frame_values(text);
  for (size_t i = 0; i < values.size(); ++i)
    CHECK(std::abs(rows[i / 3][i % 3] - values[i]) <= 1e-12 * std::max(1.0, std::abs(values[i])));
}
