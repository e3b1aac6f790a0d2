// Solving for targets in the shipped demo spaces: grab wrist targets (the sidecars' and
// random ones inside their grid), foot clearances of the step-overs, walking speed; the
// exact wrist correction; targets the space cannot reach.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <random>

#include "core/control/semantic_directions.h"
#include "core/control/solve.h"
#include "core/control/wrist_correction.h"
#include "core/demo/demo_grab.h"
#include "core/motion/kinematics.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"
#include "test_support.h"

using namespace manimo;

namespace {

struct Loaded {
  Space space;
  SpaceQuantities quantities;
};

const Loaded& demo(const std::string& group) {
  static std::map<std::string, Loaded> cache;
  auto it = cache.find(group);
  if (it == cache.end()) {
    auto s = load_space(manimo::test::source_dir() + "/assets/demo/spaces/" + group + ".space");
    REQUIRE_MESSAGE(s, s.error());
    Loaded l{std::move(*s), {}};
    l.quantities = measure_space_quantities(l.space);
    it = cache.emplace(group, std::move(l)).first;
  }
  return it->second;
}

QuantityTarget wrist_end(const Eigen::Vector3d& p) {
  return QuantityTarget{QuantityId::wrist_end, {p.x(), p.y(), p.z()}, -1};
}

// The 50 random grab targets: uniform over the sidecars' grid (x -50..10, y 90..150 cm,
// 40 cm in front: its convex hull).
std::vector<Eigen::Vector3d> random_grab_targets() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-50, 10), y(90, 150);
  std::vector<Eigen::Vector3d> t;
  for (int i = 0; i < 50; ++i) t.emplace_back(x(rng), y(rng), 40);
  return t;
}

}  // namespace

TEST_CASE("grabs: each sidecar target is met, at that clip's point") {
  const Loaded& g = demo("grab");
  for (const GrabTarget& t : demo_grab_targets()) {
    auto r = solve_targets(g.space, g.quantities, {wrist_end(t.target_cm)});
    REQUIRE_MESSAGE(r, r.error());
    INFO(t.name);
    CHECK(r->errors[0].error < 2.0);
    CHECK_FALSE(r->outside_reachable);
  }
}

// The grab space built from smoothly warped clips (core/prep/warp_fit.h): with 3 starts
// the search stopped at 0.89 cm on one of the 50 targets; 6 starts (the default) reach
// 0.49 cm there, the best that space got (a 200 x 200 grid of syntheses found no closer
// point). The space that keeps the wrist (core/space/effector_blend.h) has other samples:
// its worst target, (-12.6, 120.2), is met within 0.80 cm, and a 201 x 201 grid over the
// whole space finds nothing closer (0.81 cm): near a sample, eq. (4)'s weights map every
// direction onto nearly one, so the wrist cannot reach small pockets between the samples'.
TEST_CASE("grabs: random targets in the grid, left-right and up-down within 1 cm") {
  // A 2-D space controls two of the wrist's three coordinates (the paper's H and V): its
  // reachable wrist positions form a surface. Asked for x and y, it meets them.
  const Loaded& g = demo("grab");
  double worst = 0;
  for (const Eigen::Vector3d& t : random_grab_targets()) {
    auto r = solve_targets(g.space, g.quantities,
                           {QuantityTarget{QuantityId::wrist_end, {t.x()}, 0},
                            QuantityTarget{QuantityId::wrist_end, {t.y()}, 1}});
    REQUIRE(r);
    worst = std::max(
        worst, std::hypot(r->achieved.wrist_end.x() - t.x(), r->achieved.wrist_end.y() - t.y()));
  }
  MESSAGE("grab x,y targets: worst error " << worst << " cm");
  CHECK(worst < 1.0);
}

// The done-when line: within 2 cm without --exact (the space keeps the wrist on the chord
// between its sources, so the sidecars' plane is reachable), within 0.5 cm with it.
TEST_CASE("grabs: full 3-D targets within 2 cm; the refinement beats the best sample; --exact") {
  const Loaded& g = demo("grab");
  double sum = 0, worst = 0, worst_exact = 0, worst_change = 0;
  for (const Eigen::Vector3d& t : random_grab_targets()) {
    auto r = solve_targets(g.space, g.quantities, {wrist_end(t)});
    REQUIRE(r);
    CHECK(r->cost <= r->best_sample_cost + 1e-9);
    sum += r->errors[0].error;
    worst = std::max(worst, r->errors[0].error);
    // The solved point is the reported one: synthesising there gives the achieved wrist.
    auto again = synthesize(g.space, r->point);
    REQUIRE(again);
    const MotionQuantities q =
        measure_quantities(again->motion, g.quantities.joints, g.quantities.options);
    CHECK((q.wrist_end - r->achieved.wrist_end).norm() < 1e-9);
    // The exact finish.
    Motion m = r->motion;
    auto c = correct_wrist(m, g.quantities.joints, QuantityId::wrist_end, t, g.quantities.options);
    REQUIRE_MESSAGE(c, c.error());
    CHECK(c->error_before_cm == doctest::Approx(r->errors[0].error));
    const MotionQuantities after = measure_quantities(m, g.quantities.joints, g.quantities.options);
    CHECK((after.wrist_end - t).norm() == doctest::Approx(c->error_after_cm));
    worst_exact = std::max(worst_exact, c->error_after_cm);
    worst_change = std::max(worst_change, c->max_joint_change_deg);
  }
  MESSAGE("grab 3-D targets: mean "
          << sum / 50 << " cm, worst " << worst << " cm without --exact; worst " << worst_exact
          << " cm with it, largest joint change " << worst_change << " deg");
  CHECK(worst < 2.0);
  CHECK(sum / 50 < 0.5);
  CHECK(worst_exact < 0.5);
  CHECK(worst_change < 45);
}

TEST_CASE("the wrist correction is smooth: it fades in over the reach and leaves frame 0 alone") {
  const Loaded& g = demo("grab");
  const Eigen::Vector3d t(-30, 135, 40);
  auto r = solve_targets(g.space, g.quantities, {wrist_end(t)});
  REQUIRE(r);
  Motion m = r->motion;
  auto c = correct_wrist(m, g.quantities.joints, QuantityId::wrist_end, t, g.quantities.options);
  REQUIRE(c);
  const int w = g.quantities.joints.wrist;
  double largest_step_before = 0, largest_step_after = 0;
  WorldPose a0, a1, b0, b1;
  for (int f = 0; f + 1 < m.frame_count; ++f) {
    forward_kinematics(r->motion, f, a0), forward_kinematics(r->motion, f + 1, a1);
    forward_kinematics(m, f, b0), forward_kinematics(m, f + 1, b1);
    largest_step_before = std::max(largest_step_before, (a1.positions[w] - a0.positions[w]).norm());
    largest_step_after = std::max(largest_step_after, (b1.positions[w] - b0.positions[w]).norm());
  }
  forward_kinematics(r->motion, 0, a0), forward_kinematics(m, 0, b0);
  CHECK((a0.positions[w] - b0.positions[w]).norm() < 1e-9);
  // Spread over the reach, the offset adds little to any frame's step.
  CHECK(largest_step_after < largest_step_before + 0.5 * (c->error_before_cm + 0.1));
  CHECK(c->error_after_cm < 0.01);
}

TEST_CASE("targets outside what the space reaches are reported, not pretended") {
  const Loaded& g = demo("grab");
  for (const Eigen::Vector3d& t : {Eigen::Vector3d(60, 200, 40), Eigen::Vector3d(-20, 120, 90)}) {
    auto r = solve_targets(g.space, g.quantities, {wrist_end(t)});
    REQUIRE(r);
    CHECK(r->outside_reachable);
    CHECK(r->errors[0].error > 20);
  }
  const Loaded& s = demo("step_over");
  auto r = solve_targets(s.space, s.quantities,
                         {QuantityTarget{QuantityId::foot_clearance_left, {80}, -1}});
  REQUIRE(r);
  CHECK(r->outside_reachable);
}

TEST_CASE("step-overs: left and right foot clearance targets within 2 cm") {
  const Loaded& s = demo("step_over");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> clearance(25, 50);  // obstacle 20 cm + 5..30 cm
  double worst = 0;
  for (int i = 0; i < 30; ++i) {
    const double l = clearance(rng), r = clearance(rng);
    auto res = solve_targets(s.space, s.quantities,
                             {QuantityTarget{QuantityId::foot_clearance_left, {l}, -1},
                              QuantityTarget{QuantityId::foot_clearance_right, {r}, -1}});
    REQUIRE(res);
    worst = std::max({worst, res->errors[0].error, res->errors[1].error});
  }
  MESSAGE("step-over clearance targets: worst error " << worst << " cm");
  CHECK(worst < 2.0);
}

TEST_CASE("walks: a target root speed is met within 3 %") {
  const Loaded& w = demo("walk");
  double lo = INFINITY, hi = 0;
  for (int i = 0; i < w.space.clip_count(); ++i)
    lo = std::min(lo, w.quantities.samples[i].root_speed),
    hi = std::max(hi, w.quantities.samples[i].root_speed);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(lo, hi);
  double worst = 0;
  for (int i = 0; i < 30; ++i) {
    const double v = speed(rng);
    auto r =
        solve_targets(w.space, w.quantities, {QuantityTarget{QuantityId::root_speed, {v}, -1}});
    REQUIRE(r);
    worst = std::max(worst, r->errors[0].error / v);
  }
  MESSAGE("walk speed targets " << lo << ".." << hi << " cm/s: worst relative error " << worst);
  CHECK(worst < 0.03);
}

TEST_CASE("solve errors: no targets, a quantity the skeleton cannot measure") {
  const Loaded& g = demo("grab");
  CHECK(solve_targets(g.space, g.quantities, {}).error() ==
        "solve: no targets given (--target NAME=VALUE)");
  SpaceQuantities no_wrist = g.quantities;
  for (MotionQuantities& q : no_wrist.samples) q.wrist_end.setConstant(NAN);
  CHECK(solve_targets(g.space, no_wrist, {wrist_end(Eigen::Vector3d(0, 100, 40))}).error() ==
        "solve: this space's motions have no wrist_end (the skeleton lacks the joint it "
        "measures)");
}

TEST_CASE("semantic directions: the grabs' H and V, the step-overs' L and R") {
  const Loaded& g = demo("grab");
  const auto grab_dirs = principal_directions(g.space.coords, quantity_columns(g.quantities),
                                              {"wrist_end.x", "wrist_end.y"});
  REQUIRE(grab_dirs.size() == 2);
  CHECK(grab_dirs[0].quantity != grab_dirs[1].quantity);
  // Near-orthogonal, as the paper's Fig. 6 finds.
  CHECK(std::abs(grab_dirs[0].direction.dot(grab_dirs[1].direction)) < 0.2);
  const Loaded& s = demo("step_over");
  const auto step_dirs = principal_directions(s.space.coords, quantity_columns(s.quantities),
                                              {"foot_clearance_left", "foot_clearance_right"});
  REQUIRE(step_dirs.size() == 2);
  // Walking along a direction raises the quantity it is labelled with.
  for (const SemanticDirection& d : step_dirs) {
    CHECK(d.change_per_unit > 0);
    const Eigen::VectorXd centre =
        0.5 *
        (s.space.coords.colwise().minCoeff() + s.space.coords.colwise().maxCoeff()).transpose();
    const double step =
        0.1 * (s.space.coords.colwise().maxCoeff() - s.space.coords.colwise().minCoeff()).norm();
    auto a = synthesize(s.space, centre - step * d.direction);
    auto b = synthesize(s.space, centre + step * d.direction);
    REQUIRE(a);
    REQUIRE(b);
    const MotionQuantities qa =
        measure_quantities(a->motion, s.quantities.joints, s.quantities.options);
    const MotionQuantities qb =
        measure_quantities(b->motion, s.quantities.joints, s.quantities.options);
    const bool left = d.quantity == "foot_clearance_left";
    CHECK((left ? qb.foot_clearance_left - qa.foot_clearance_left
                : qb.foot_clearance_right - qa.foot_clearance_right) > 0);
  }
  // A gradient field over a quantity: one arrow per lattice point.
  const GradientField f =
      gradient_field(s.space.coords, quantity_columns(s.quantities)[6].values, 5);
  CHECK(f.points.size() == 25);
  CHECK(strip_points(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), 3)[1].isApprox(
      Eigen::Vector2d(0.5, 1)));
}
