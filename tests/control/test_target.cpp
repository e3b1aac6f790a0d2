// Targets as --target gives them: parsing, the errors a user sees, and the error measure.
#include <doctest/doctest.h>

#include "core/control/target.h"

using namespace manimo;

TEST_CASE("targets parse by name, with three numbers for a position or one for a scalar") {
  auto t = parse_quantity_target("wrist_peak=10,120.5,-40");
  REQUIRE_MESSAGE(t, t.error());
  CHECK(t->id == QuantityId::wrist_peak);
  CHECK(t->value == std::vector<double>{10, 120.5, -40});
  CHECK(t->component == -1);
  CHECK(format_quantity_target(*t) == "wrist_peak=10,120.5,-40");
  auto s = parse_quantity_target("root_speed=120");
  REQUIRE(s);
  CHECK(s->value == std::vector<double>{120});
  auto y = parse_quantity_target("wrist_end.y=130");
  REQUIRE_MESSAGE(y, y.error());
  CHECK(y->component == 1);
  CHECK(format_quantity_target(*y) == "wrist_end.y=130");
}

TEST_CASE("a bad target says what is wrong and what is expected") {
  CHECK(parse_quantity_target("wrist_peak").error() ==
        "--target 'wrist_peak': expected NAME=VALUE (NAME one of wrist_peak, wrist_end, "
        "foot_clearance_left, foot_clearance_right, root_speed, cadence, turn_rate)");
  CHECK(parse_quantity_target("elbow=1").error().rfind(
            "--target 'elbow=1': unknown quantity 'elbow'", 0) == 0);
  CHECK(parse_quantity_target("wrist_peak=1,2").error() ==
        "--target 'wrist_peak=1,2': wrist_peak takes 3 numbers (X,Y,Z in the body frame, cm), "
        "got 2");
  CHECK(parse_quantity_target("cadence=fast").error() ==
        "--target 'cadence=fast': 'fast' is not a number");
  CHECK(parse_quantity_target("root_speed=nan").error() ==
        "--target 'root_speed=nan': 'nan' is not a number");
  CHECK(parse_quantity_target("root_speed.x=1").error() ==
        "--target 'root_speed.x=1': only root_speed (a 3-vector quantity) takes .x, .y or .z");
  CHECK_FALSE(parse_quantity_target("wrist_end.w=1"));
}

TEST_CASE("target error: Euclidean in the quantity's unit, tolerance absolute or relative") {
  MotionQuantities q;
  q.wrist_end = Eigen::Vector3d(3, 4, 0);
  q.root_speed = 100;
  const TargetError e = target_error(*parse_quantity_target("wrist_end=0,0,0"), q);
  CHECK(e.error == doctest::Approx(5));
  CHECK(e.tolerance == 2);
  CHECK_FALSE(e.reached());
  const TargetError x = target_error(*parse_quantity_target("wrist_end.x=2"), q);
  CHECK(x.error == doctest::Approx(1));
  CHECK(x.reached());
  const TargetError v = target_error(*parse_quantity_target("root_speed=110"), q);
  CHECK(v.error == doctest::Approx(10));
  CHECK(v.tolerance == doctest::Approx(3.3));  // 3 % of the target
  // The cost weighs each target by its tolerance.
  CHECK(target_cost(
            {*parse_quantity_target("wrist_end.x=2"), *parse_quantity_target("root_speed=110")},
            q) == doctest::Approx(0.25 + (10 / 3.3) * (10 / 3.3)));
  // An unmeasurable quantity is never reached.
  CHECK_FALSE(target_error(*parse_quantity_target("cadence=100"), q).reached());
}
