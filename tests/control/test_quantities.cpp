// Physical quantities measured on the demo library, whose sidecars say what each clip was
// generated to do (wrist targets, foot clearances, walking speed and stride), and on
// motions built here with a known turn.
#include <doctest/doctest.h>

#include <cmath>

#include "core/control/quantities.h"
#include "core/control/space_quantities.h"
#include "core/demo/demo_library.h"
#include "core/demo/demo_step_over.h"
#include "core/motion/body_frame.h"
#include "core/space/space_file.h"
#include "test_support.h"

using namespace manimo;

namespace {

const std::vector<DemoClip>& clips() {
  static const std::vector<DemoClip> c = make_demo_clips();
  return c;
}

MotionQuantities measure(const Motion& m, bool cyclic = false) {
  QuantityOptions o;
  o.cyclic = cyclic;
  return measure_quantities(m, quantity_joints_of({&m}), o);
}

// The motion turned by `heading_rad` about +Y and moved by `shift` in world space.
Motion moved(Motion m, double heading_rad, const Eigen::Vector3d& shift) {
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(heading_rad, Eigen::Vector3d::UnitY()));
  for (int f = 0; f < m.frame_count; ++f) {
    m.rotation(f, 0) = yaw * m.rotation(f, 0);
    m.translation(f, 0) = yaw * m.translation(f, 0) + shift;
  }
  return m;
}

}  // namespace

TEST_CASE("the catalogue names every quantity once, with its unit and size") {
  CHECK(quantity_names() ==
        "wrist_peak, wrist_end, foot_clearance_left, foot_clearance_right, root_speed, cadence, "
        "turn_rate");
  CHECK(quantity_index("wrist_end") == 1);
  CHECK(quantity_index("wrist") == -1);
  CHECK(quantity_info(QuantityId::wrist_peak).size == 3);
  CHECK(std::string(quantity_info(QuantityId::root_speed).unit) == "cm/s");
}

TEST_CASE("a grab's wrist ends at its sidecar target, in the body frame at the start") {
  int grabs = 0;
  for (const DemoClip& c : clips()) {
    if (c.group != "grab") continue;
    ++grabs;
    const Eigen::Vector3d target(c.parameters["target_cm"][0], c.parameters["target_cm"][1],
                                 c.parameters["target_cm"][2]);
    const MotionQuantities q = measure(c.motion);
    INFO(c.name);
    CHECK((q.wrist_end - target).norm() < 0.01);
    // The hand rises to the target and holds there: the peak is the target too.
    CHECK((q.wrist_peak - target).norm() < 0.5);
    CHECK(q.wrist_peak_frame >= 60);
    // The feet stay planted and the root in place.
    CHECK(q.foot_clearance_left < 0.5);
    CHECK(q.root_speed < 0.5);
    CHECK(q.cadence == 0);
    // Turned and moved in the world, it measures the same.
    const MotionQuantities m = measure(moved(c.motion, 2.0, Eigen::Vector3d(300, 0, -120)));
    CHECK((m.wrist_end - q.wrist_end).norm() < 1e-6);
    CHECK((m.wrist_peak - q.wrist_peak).norm() < 1e-6);
  }
  CHECK(grabs == 9);
}

TEST_CASE("a step-over lifts each foot by the obstacle's height plus its sidecar clearance") {
  int steps = 0;
  for (const DemoClip& c : clips()) {
    if (c.group != "step_over") continue;
    ++steps;
    const MotionQuantities q = measure(c.motion);
    INFO(c.name);
    const double left = c.parameters["left_clearance_cm"],
                 right = c.parameters["right_clearance_cm"];
    CHECK(q.foot_clearance_left ==
          doctest::Approx(StepOverObstacle::height_cm + left).epsilon(0.02));
    CHECK(q.foot_clearance_right ==
          doctest::Approx(StepOverObstacle::height_cm + right).epsilon(0.02));
  }
  CHECK(steps == 9);
}

TEST_CASE("a walk's root speed, cadence and turn rate follow its sidecar") {
  int walks = 0;
  for (const DemoClip& c : clips()) {
    if (c.group != "walk") continue;
    ++walks;
    const MotionQuantities q = measure(c.motion);
    INFO(c.name);
    const double speed = c.parameters["speed_cm_s"], stride = c.parameters["stride_cm"];
    CHECK(q.root_speed == doctest::Approx(speed).epsilon(0.02));
    // Two steps per gait cycle of stride / speed seconds.
    const double steps_per_min = 2 * 60 * speed / stride;
    CHECK(q.cadence == doctest::Approx(steps_per_min).epsilon(0.15));
    CHECK(std::abs(q.turn_rate) < 1.0);
    CHECK(q.foot_clearance_left > 3);
  }
  CHECK(walks == 12);
}

TEST_CASE("turn rate: a body turning at a known rate, toward +X positive") {
  const DemoClip& grab = clips().front();
  Motion m = grab.motion;
  const double rate_deg_s = 45;
  for (int f = 0; f < m.frame_count; ++f) {
    const double h = rate_deg_s * M_PI / 180 * f * m.frame_time_s;
    m.rotation(f, 0) = Eigen::Quaterniond(Eigen::AngleAxisd(h, Eigen::Vector3d::UnitY())) *
                       grab.motion.rotation(f, 0);
  }
  // On top of the grab's own slight turn (its hips twist toward the target).
  const double own = measure(grab.motion).turn_rate;
  CHECK(std::abs(own) < 0.1);
  CHECK(measure(m).turn_rate == doctest::Approx(rate_deg_s + own).epsilon(1e-9));
  // As one cycle of a loop the step from the last frame back to the first counts too:
  // the same rate over one more frame step.
  CHECK(measure(m, true).turn_rate ==
        doctest::Approx(rate_deg_s + measure(grab.motion, true).turn_rate).epsilon(1e-9));
}

TEST_CASE("a skeleton without a wrist or feet measures NaN for those, never garbage") {
  Skeleton s;
  s.joints.push_back(Joint{"root", -1, Eigen::Vector3d::Zero(), {}, false, "", {}});
  s.joints[0].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                          Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  Motion m = make_rest_motion(s, 10, 1.0 / 30);
  for (int f = 0; f < 10; ++f) m.translation(f, 0) = Eigen::Vector3d(0, 90, 3.0 * f);
  const MotionQuantities q = measure(m);
  CHECK(std::isnan(q.wrist_peak.x()));
  CHECK(std::isnan(q.foot_clearance_left));
  CHECK(q.root_speed == doctest::Approx(90.0));  // 3 cm a frame at 30 fps
  CHECK(std::isnan(measure(make_rest_motion(s, 1, 1.0 / 30)).root_speed));
}

TEST_CASE("a space's quantity columns: one per component, constant ones flagged") {
  auto space = load_space(manimo::test::source_dir() + "/assets/demo/spaces/step_over.space");
  REQUIRE_MESSAGE(space, space.error());
  const SpaceQuantities q = measure_space_quantities(*space);
  REQUIRE(q.samples.size() == static_cast<size_t>(space->sample_count()));
  const std::vector<QuantityColumnValues> columns = quantity_columns(q);
  REQUIRE(columns.size() == 11);
  CHECK(columns[0].name == "wrist_peak.x");
  CHECK(columns[10].name == "turn_rate");
  auto column = [&](const std::string& name) {
    for (const QuantityColumnValues& c : columns)
      if (c.name == name) return c;
    FAIL("no column " << name);
    return columns[0];
  };
  // The step-overs' hand ends where it starts; their feet vary.
  CHECK(column("wrist_end.y").constant);
  CHECK_FALSE(column("foot_clearance_left").constant);
  CHECK_FALSE(column("foot_clearance_right").constant);
  // The source clips' values are the clips' own quantities.
  for (int i = 0; i < space->clip_count(); ++i)
    CHECK(column("foot_clearance_left").values[i] == q.samples[i].foot_clearance_left);
}
