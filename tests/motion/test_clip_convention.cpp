// Up axis and unit detection, and the conversion to the internal convention (Y-up, cm).
// The Z-up and metre copies are made here with Blender's own mapping (a BVH point (x, y, z)
// becomes (x, -z, y) on a default import), independently of the code under test.
#include <doctest/doctest.h>

#include <cmath>

#include "core/bvh/bvh.h"
#include "core/motion/clip_convention.h"
#include "core/motion/kinematics.h"
#include "restyled_motion.h"
#include "test_support.h"

using namespace manimo;

namespace {

Motion demo_walk() {
  auto r = read_bvh(test::source_dir() + "/assets/demo/walk/walk_catwalk_1.bvh");
  REQUIRE_MESSAGE(r.ok(), r.error());
  return r->motion;
}

using test::restyled;

const Eigen::Matrix3d kBlenderZUp =
    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();

double worst_distance(const Motion& a, const Motion& b) {
  double worst = 0;
  for (int f = 0; f < a.frame_count; ++f) {
    const WorldPose pa = forward_kinematics(a, f), pb = forward_kinematics(b, f);
    for (int j = 0; j < a.joint_count(); ++j) {
      worst = std::max(worst, (pa.positions[j] - pb.positions[j]).norm());
      worst = std::max(worst, (pa.end_sites[j] - pb.end_sites[j]).norm());
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("the options parse auto, the axes and the units, and name a bad value") {
  auto c = parse_convention_choice("auto", "auto");
  REQUIRE(c.ok());
  CHECK_FALSE(c->up.has_value());
  CHECK_FALSE(c->unit.has_value());
  c = parse_convention_choice("z", "m");
  REQUIRE(c.ok());
  CHECK(*c->up == UpAxis::Z);
  CHECK(*c->unit == LengthUnit::Metre);
  CHECK(parse_convention_choice("x", "auto").error() == "--up must be auto, y or z (got 'x')");
  CHECK(parse_convention_choice("y", "mm").error() ==
        "--unit must be auto, cm, m or in (got 'mm')");
  CHECK(convention_name({UpAxis::Z, LengthUnit::Inch}) == "Z-up, in");
}

TEST_CASE("the demo walk is detected as Y-up centimetres from its body height") {
  const ConventionGuess g = detect_convention(demo_walk());
  CHECK(g.convention == ClipConvention{});
  CHECK(g.unit_certain);
  CHECK(g.height == doctest::Approx(170).epsilon(0.05));
}

TEST_CASE("Z-up, metre and inch copies are detected and come back to the source") {
  const Motion source = demo_walk();
  struct Case {
    Eigen::Matrix3d rotation;
    double scale;
    ClipConvention expected;
  };
  const Case cases[] = {{kBlenderZUp, 1.0, {UpAxis::Z, LengthUnit::Centimetre}},
                        {Eigen::Matrix3d::Identity(), 0.01, {UpAxis::Y, LengthUnit::Metre}},
                        {kBlenderZUp, 0.01, {UpAxis::Z, LengthUnit::Metre}},
                        {kBlenderZUp, 1 / 2.54, {UpAxis::Z, LengthUnit::Inch}}};
  for (const Case& c : cases) {
    CAPTURE(convention_name(c.expected));
    Motion copy = restyled(source, c.rotation, c.scale);
    const ConventionGuess g = detect_convention(copy);
    CHECK(g.convention == c.expected);
    CHECK(g.unit_certain);
    convert_to_internal(copy, g.convention);
    CHECK(worst_distance(source, copy) < 1e-9);
    // The rest pose stays a rest pose: OFFSETs come back too, not only world positions.
    for (int j = 0; j < source.joint_count(); ++j)
      CHECK((copy.skeleton().joints[j].offset - source.skeleton().joints[j].offset).norm() < 1e-9);
    // And back out in the source's convention.
    convert_from_internal(copy, c.expected);
    CHECK(worst_distance(restyled(source, c.rotation, c.scale), copy) < 1e-9);
  }
}

TEST_CASE("a body that fits no unit is flagged, and the matrix is what the header says") {
  Motion tiny = restyled(demo_walk(), Eigen::Matrix3d::Identity(), 1e-4);
  CHECK_FALSE(detect_convention(tiny).unit_certain);
  const Eigen::Matrix3d m = to_internal_matrix({UpAxis::Z, LengthUnit::Metre});
  CHECK((m * Eigen::Vector3d(1, 2, 3) - Eigen::Vector3d(100, 300, -200)).norm() < 1e-12);
}
