// Leave-one-out on the shared hand raises: each clip's own wrist peak is the target in a
// space built from the other 34, as a new user would ask for a take the space has never
// seen. Compared with placing the clip by projection (`manimo project`) and synthesising
// there, and with taking the nearest clip.
#include <doctest/doctest.h>

#include <filesystem>

#include "core/bvh/clip_inputs.h"
#include "core/control/solve.h"
#include "core/space/space_builder.h"
#include "core/space/space_projection.h"
#include "core/space/synthesis.h"
#include "test_support.h"

using namespace manimo;

TEST_CASE("hand raises, leave one out: the solved wrist peak is within 2 cm on average") {
  MANIMO_REQUIRE_BANDAI(dir);
  const std::vector<std::string> files = manimo::test::bandai_files("raise-up-right-hand");
  REQUIRE(files.size() == 35);
  std::vector<std::string> warnings;
  auto clips = read_source_clips(files, warnings);
  REQUIRE_MESSAGE(clips, clips.error());
  double solved_sum = 0, projected_sum = 0, nearest_sum = 0;
  for (size_t i = 0; i < clips->size(); ++i) {
    std::vector<SourceClip> rest;
    for (size_t j = 0; j < clips->size(); ++j)
      if (j != i) rest.push_back((*clips)[j]);
    SpaceParameters p;
    p.samples = 600;
    p.time_limit_s = 60;  // never the limit: the build must not depend on the machine's speed
    auto space = build_space(rest, p);
    REQUIRE_MESSAGE(space, space.error());
    const SpaceQuantities q = measure_space_quantities(*space);
    const Motion& held = (*clips)[i].motion;
    const MotionQuantities target = measure_quantities(held, quantity_joints_of({&held}));
    const Eigen::Vector3d peak = target.wrist_peak;
    auto r = solve_targets(
        *space, q, {QuantityTarget{QuantityId::wrist_peak, {peak.x(), peak.y(), peak.z()}, -1}});
    REQUIRE_MESSAGE(r, r.error());
    solved_sum += r->errors[0].error;
    auto projector = make_space_projector(*space);
    REQUIRE(projector);
    auto placed = project_clip(*space, *projector, (*clips)[i]);
    REQUIRE(placed);
    auto at = synthesize(*space, placed->coordinates);
    REQUIRE(at);
    projected_sum += (measure_quantities(at->motion, q.joints, q.options).wrist_peak - peak).norm();
    nearest_sum += (q.samples[placed->nearest_clip].wrist_peak - peak).norm();
  }
  const double n = static_cast<double>(clips->size());
  MESSAGE("wrist peak error, mean over 35 held-out raises: solved "
          << solved_sum / n << " cm, projected " << projected_sum / n << " cm, nearest clip "
          << nearest_sum / n << " cm");
  CHECK(solved_sum / n < 2.0);
  CHECK(solved_sum < projected_sum);
  CHECK(solved_sum < nearest_sum);
}
