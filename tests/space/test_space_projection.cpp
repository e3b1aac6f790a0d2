// Placing clips in a built space (core/space/space_projection.h): Procrustes against a
// known rotation and shift, a space's own clips projecting onto their own points, and the
// refusals (another skeleton, too few frames).
#include <doctest/doctest.h>

#include <cmath>

#include "core/space/space_builder.h"
#include "core/space/space_projection.h"
#include "point_sets.h"
#include "read_clips.h"

using namespace manimo;
using namespace manimo::test;

TEST_CASE("procrustes_fit recovers a known rotation, reflection and shift") {
  const Eigen::MatrixXd from = random_points(12, 2, 21) * 3.0;
  const double a = 0.7;
  Eigen::Matrix2d r;
  r << std::cos(a), std::sin(a), -std::sin(a), std::cos(a);
  Eigen::Matrix2d flip = r;
  flip.col(0) *= -1.0;  // a reflection is allowed too
  for (const Eigen::Matrix2d& rot : {r, flip}) {
    const Eigen::RowVector2d shift(5.0, -2.0);
    const Eigen::MatrixXd to = (from * rot).rowwise() + shift;
    Eigen::RowVectorXd from_mean, to_mean;
    Eigen::MatrixXd rotation;
    procrustes_fit(from, to, from_mean, to_mean, rotation);
    CHECK((rotation - rot).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((from_mean - from.colwise().mean()).norm() < 1e-12);
    CHECK((to_mean - to.colwise().mean()).norm() < 1e-12);
    const Eigen::MatrixXd mapped = ((from.rowwise() - from_mean) * rotation).rowwise() + to_mean;
    CHECK((mapped - to).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("a space's own clips project onto their own points, nearest to themselves") {
  const std::vector<SourceClip> clips = read_demo_clips("grab");
  SpaceParameters p;
  p.cycle = CycleMode::None;
  p.samples = 40;
  auto space = build_space(clips, p);
  REQUIRE_MESSAGE(space.ok(), space.error());
  // From the terms the builder stored, and by re-running the ISOMAP (older space files).
  for (ProjectorSource source : {ProjectorSource::Stored, ProjectorSource::Rebuild}) {
    auto projector = make_space_projector(*space, source);
    REQUIRE_MESSAGE(projector.ok(), projector.error());
    CHECK(projector->rebuilt == (source == ProjectorSource::Rebuild));
    CHECK(projector->fit_error < 1e-6);
    if (source == ProjectorSource::Rebuild)
      CHECK(projector->features.rows() == space->sample_count() - space->placed_samples);
    const double extent =
        (space->coords.colwise().maxCoeff() - space->coords.colwise().minCoeff()).norm();
    for (int i = 0; i < space->clip_count(); ++i) {
      auto r = project_clip(*space, *projector, clips[i]);
      REQUIRE_MESSAGE(r.ok(), r.error());
      CHECK(r->nearest_clip == i);
      CHECK(r->nearest_distance < 1e-6);
      REQUIRE(r->coordinates.size() == space->dims());
      CHECK((r->coordinates.transpose() - space->coords.row(i)).norm() < 1e-6 * extent);
    }
  }
  // Prepared like the space's clips: the space's frame count, frame time and skeleton.
  auto prepared = prepare_clip_for_space(*space, clips[3]);
  REQUIRE(prepared.ok());
  CHECK(prepared->frame_count == space->frames);
  CHECK(prepared->frame_time_s == space->frame_time_s);
  CHECK(skeleton_difference(prepared->skeleton(), space->skeleton) == "");
}

TEST_CASE("a clip with another skeleton or fewer than 2 frames is refused, naming it") {
  const std::vector<SourceClip> clips = read_demo_clips("grab");
  SpaceParameters p;
  p.cycle = CycleMode::None;
  auto space = build_space(clips, p);
  REQUIRE_MESSAGE(space.ok(), space.error());

  SourceClip other = clips[0];
  Skeleton renamed = other.motion.skeleton();
  renamed.joints[1].name = "Renamed";
  other.motion.set_skeleton(renamed);
  other.file = "other.bvh";
  auto r = prepare_clip_for_space(*space, other);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().rfind("other.bvh: its skeleton differs from the space's: ", 0) == 0);
  CHECK(r.error().find("Renamed") != std::string::npos);

  SourceClip one = clips[0];
  one.file = "";
  one.name = "one_frame";
  one.motion.frame_count = 1;
  one.motion.rotations.resize(one.motion.joint_count());
  one.motion.translations.resize(one.motion.joint_count());
  auto short_clip = prepare_clip_for_space(*space, one);
  REQUIRE_FALSE(short_clip.ok());
  CHECK(short_clip.error() == "one_frame: a clip needs at least 2 frames (it has 1)");
}
