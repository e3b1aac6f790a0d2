// The effector-preserving blend (core/space/effector_blend.h): synthesis in a space built
// with keep_effector puts the effector, frame by frame, where the weighted mean of its
// sources' body-frame trajectories is; dense samples follow the same rule; the option
// round-trips through the space file, and files written before it (version 4) still load.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/motion/kinematics.h"
#include "core/motion/two_bone_ik.h"
#include "core/space/effector_blend.h"
#include "core/space/sample_replay.h"
#include "core/space/space_builder.h"
#include "core/space/space_file.h"
#include "core/space/synthesis.h"
#include "read_clips.h"
#include "test_support.h"

using namespace manimo;

namespace {

// A small grab space built here with the option (600 samples would take longer).
const Space& grab_space_keeping_wrist() {
  static const Space space = [] {
    SpaceParameters p;
    p.samples = 120;
    p.time_limit_s = 30;
    p.cycle = CycleMode::None;
    p.keep_effector = "RightHand";
    auto s = build_space(test::read_demo_clips("grab"), p);
    REQUIRE_MESSAGE(s, s.error());
    return std::move(*s);
  }();
  return space;
}

// The blend of the sources' tracks that synthesis should meet, per frame.
EffectorTrack expected_track(const Space& s, const std::vector<int>& sources,
                             const std::vector<double>& weights) {
  EffectorTrack t(static_cast<size_t>(s.frames), Eigen::Vector3d::Zero());
  double total = 0;
  for (double w : weights) total += w;
  for (size_t i = 0; i < sources.size(); ++i) {
    const EffectorTrack own = effector_track(s.samples[sources[i]], s.effector);
    for (int f = 0; f < s.frames; ++f) t[f] += weights[i] / total * own[f];
  }
  return t;
}

double largest_gap(const EffectorTrack& a, const EffectorTrack& b) {
  double worst = 0;
  for (size_t f = 0; f < a.size(); ++f) worst = std::max(worst, (a[f] - b[f]).norm());
  return worst;
}

}  // namespace

TEST_CASE("reach_keeping_bend puts the end on the goal, keeps bone lengths and the bend plane") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    // A chain: root joint at S with a random world orientation, bones along local -Y.
    const Eigen::Quaterniond above =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    Eigen::Quaterniond root_local =
        Eigen::Quaterniond(1, 0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)).normalized();
    Eigen::Quaterniond mid_local(
        Eigen::AngleAxisd(0.3 + 1.5 * (u(rng) + 1) / 2, Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d S(u(rng), u(rng), u(rng)), bone(0, -28, 0), bone2(0, -25, 0);
    auto pose = [&](Eigen::Vector3d& E, Eigen::Vector3d& W, Eigen::Quaterniond& root_world) {
      root_world = above * root_local;
      E = S + root_world * bone;
      W = E + root_world * mid_local * bone2;
    };
    Eigen::Vector3d E, W;
    Eigen::Quaterniond root_world;
    pose(E, W, root_world);
    const Eigen::Vector3d normal = (S - E).cross(W - E).normalized();
    const Eigen::Vector3d goal = W + 6.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const bool reached =
        reach_keeping_bend(S, E, W, above, root_world, goal, root_local, mid_local);
    Eigen::Vector3d E2, W2;
    Eigen::Quaterniond root_world2;
    pose(E2, W2, root_world2);
    if (!reached) continue;
    CHECK((W2 - goal).norm() < 1e-9);
    CHECK((E2 - S).norm() == doctest::Approx(28));
    CHECK((W2 - E2).norm() == doctest::Approx(25));
    // The bend plane turns only by the upper bone's swing: no twist about the chain's line
    // beyond it, so a small goal change is a small change (the plane stays near its old one).
    const Eigen::Vector3d normal2 = (S - E2).cross(W2 - E2).normalized();
    CHECK(normal.dot(normal2) > 0.5);
  }
}

TEST_CASE("effector_chain: a named joint two below the body root, clear errors otherwise") {
  const Space& s = grab_space_keeping_wrist();
  REQUIRE(s.effector.enabled());
  CHECK(s.skeleton.joints[s.effector.effector()].name == "RightHand");
  auto none = effector_chain(s.skeleton, s.body(), "");
  REQUIRE(none);
  CHECK_FALSE(none->enabled());
  CHECK(effector_chain(s.skeleton, s.body(), "Nose").error() ==
        "keep effector: the skeleton has no joint named \"Nose\"");
  CHECK(effector_chain(s.skeleton, s.body(), "Spine").error() ==
        "keep effector: \"Spine\" needs two joints above it below the body root (a shoulder and "
        "an elbow)");
  SpaceParameters p;
  p.keep_effector = "Nose";
  auto built = build_space(test::read_demo_clips("grab"), p);
  CHECK(built.error() == "keep effector: the skeleton has no joint named \"Nose\"");
}

TEST_CASE("synthesis keeps the wrist on its sources' blended trajectory; dense samples too") {
  const Space& s = grab_space_keeping_wrist();
  std::mt19937 rng(11);
  const Eigen::VectorXd lo = s.coords.colwise().minCoeff(), hi = s.coords.colwise().maxCoeff();
  Space plain = s;  // the same samples, blended by eqs. (4)-(5) alone
  plain.effector = EffectorChain{};
  plain.effector_tracks.clear();
  double worst = 0, plain_worst = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd p(2);
    for (int c = 0; c < 2; ++c)
      p[c] = lo[c] + (hi[c] - lo[c]) * std::uniform_real_distribution<double>(0, 1)(rng);
    auto r = synthesize(s, p);
    REQUIRE(r);
    const EffectorTrack want = expected_track(s, r->neighbors, r->weights);
    worst = std::max(worst, largest_gap(effector_track(r->motion, s.effector), want));
    auto q = synthesize(plain, p);
    REQUIRE(q);
    plain_worst = std::max(plain_worst, largest_gap(effector_track(q->motion, s.effector), want));
    // Only the arm above the wrist changes: every other joint as eq. (5) blends it.
    const int shoulder = s.effector.path[s.effector.path.size() - 3];
    const int elbow = s.effector.path[s.effector.path.size() - 2];
    for (int j = 0; j < s.skeleton.joint_count(); ++j)
      if (j != shoulder && j != elbow)
        for (int f = 0; f < s.frames; f += 7)
          CHECK(r->motion.rotation(f, j).coeffs() == q->motion.rotation(f, j).coeffs());
  }
  MESSAGE("wrist off its blended trajectory: " << worst << " cm kept, " << plain_worst
                                               << " cm by eqs. (4)-(5) alone");
  CHECK(worst < 1e-6);
  // Eq. (5) alone on these samples (each already on its chord) leaves the arc between
  // neighbours: 0.81 cm here; between the clips themselves it is centimetres.
  CHECK(plain_worst > 0.2);
  // Every dense sample was made by the same rule from its recipe.
  double dense_worst = 0;
  for (int i = s.clip_count(); i < s.sample_count(); ++i) {
    const SampleRecipe& rec = s.recipes[i - s.clip_count()];
    dense_worst = std::max(dense_worst, largest_gap(s.effector_tracks[i],
                                                    expected_track(s, rec.sources, rec.weights)));
    CHECK(s.effector_tracks[i] == effector_track(s.samples[i], s.effector));
  }
  CHECK(dense_worst < 1e-6);
}

// The pass runs on blocks of frames (core/motion/reach_frames.h); a motion whose length is
// not a multiple of the block, or shorter than one, must come out as the one-frame IK gives
// frame by frame, and the frames past the end must not be written.
TEST_CASE("keep_effector on blocks of frames equals reach_keeping_bend frame by frame") {
  const Space& s = grab_space_keeping_wrist();
  const EffectorChain& c = s.effector;
  const size_t n = c.path.size();
  const int shoulder = c.path[n - 3], elbow = c.path[n - 2], above = c.path[n - 4];
  const std::vector<int> sources{0, 4, 8};
  const std::vector<double> weights{0.5, 0.3, 0.2};
  for (int frames : {1, 2, 7, 8, 9, 15, 16, 17, 90}) {
    CAPTURE(frames);
    std::vector<Motion> cut(sources.size());
    std::vector<const Motion*> from;
    std::vector<EffectorTrack> tracks;
    for (size_t i = 0; i < sources.size(); ++i) {
      const Motion& m = s.samples[sources[i]];
      cut[i] = m;
      cut[i].frame_count = frames;
      cut[i].rotations.resize(static_cast<size_t>(frames) * m.joint_count());
      cut[i].translations.resize(static_cast<size_t>(frames) * m.joint_count());
      from.push_back(&cut[i]);
      tracks.push_back(effector_track(cut[i], c));
    }
    std::vector<const EffectorTrack*> use;
    for (const EffectorTrack& t : tracks) use.push_back(&t);
    Motion blocks = blend_motions(from, weights, s.body());
    Motion by_frame = blocks;
    keep_effector(c, use, weights, blocks);
    for (int f = 0; f < frames; ++f) {
      const WorldPose p = forward_kinematics(by_frame, f);
      // The goal: the weighted mean of the tracks, from the body frame to the world.
      Eigen::Vector3d goal_body = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < tracks.size(); ++i) goal_body += weights[i] * tracks[i][f];
      const Eigen::Vector3d root = p.positions[c.body_root];
      const Eigen::Vector3d fwd = p.orientations[c.body_root] * c.forward_local;
      const double len = std::sqrt(fwd.x() * fwd.x() + fwd.z() * fwd.z());
      const double sn = fwd.x() / len, cs = fwd.z() / len;
      const Eigen::Vector3d goal(root.x() + goal_body.x() * cs + goal_body.z() * sn, goal_body.y(),
                                 root.z() - goal_body.x() * sn + goal_body.z() * cs);
      reach_keeping_bend(p.positions[shoulder], p.positions[elbow], p.positions[c.effector()],
                         p.orientations[above], p.orientations[shoulder], goal,
                         by_frame.rotation(f, shoulder), by_frame.rotation(f, elbow));
      for (int j : {shoulder, elbow})
        CHECK((blocks.rotation(f, j).coeffs() - by_frame.rotation(f, j).coeffs()).norm() < 1e-12);
    }
    CHECK(blocks.rotations.size() == static_cast<size_t>(frames) * s.skeleton.joint_count());
    // And the wrist is where the tracks' mean puts it.
    CHECK(largest_gap(effector_track(blocks, c), [&] {
            EffectorTrack t(frames, Eigen::Vector3d::Zero());
            for (int f = 0; f < frames; ++f)
              for (size_t i = 0; i < tracks.size(); ++i) t[f] += weights[i] * tracks[i][f];
            return t;
          }()) < 1e-9);
  }
}

TEST_CASE("the kept wrist moves smoothly: no frame-to-frame pop beyond eq. (5)'s own") {
  const Space& s = grab_space_keeping_wrist();
  Space plain = s;
  plain.effector = EffectorChain{};
  plain.effector_tracks.clear();
  const int w = s.effector.effector();
  const Eigen::VectorXd centre =
      0.5 * (s.coords.colwise().minCoeff() + s.coords.colwise().maxCoeff()).transpose();
  auto a = synthesize(s, centre), b = synthesize(plain, centre);
  REQUIRE(a);
  REQUIRE(b);
  double step_kept = 0, step_plain = 0, accel_kept = 0, accel_plain = 0;
  const auto pa = joint_positions_all_frames(a->motion), pb = joint_positions_all_frames(b->motion);
  const int jc = s.skeleton.joint_count();
  for (int f = 1; f + 1 < s.frames; ++f) {
    auto at = [&](const std::vector<Eigen::Vector3d>& p, int g) { return p[g * jc + w]; };
    step_kept = std::max(step_kept, (at(pa, f) - at(pa, f - 1)).norm());
    step_plain = std::max(step_plain, (at(pb, f) - at(pb, f - 1)).norm());
    accel_kept = std::max(accel_kept, (at(pa, f + 1) - 2 * at(pa, f) + at(pa, f - 1)).norm());
    accel_plain = std::max(accel_plain, (at(pb, f + 1) - 2 * at(pb, f) + at(pb, f - 1)).norm());
  }
  CHECK(step_kept < 1.1 * step_plain);
  CHECK(accel_kept < 1.5 * accel_plain + 0.05);
}

TEST_CASE("keep_effector round-trips through the space file; version 4 files still load") {
  const Space& s = grab_space_keeping_wrist();
  const std::string bytes = encode_space(s);
  auto back = decode_space(bytes, "grab.space");
  REQUIRE_MESSAGE(back, back.error());
  CHECK(back->file_version == 5);
  CHECK(back->parameters.keep_effector == "RightHand");
  CHECK(back->effector.path == s.effector.path);
  REQUIRE(back->samples.size() == s.samples.size());
  for (size_t i = 0; i < s.samples.size(); ++i) {
    CHECK(back->samples[i].rotations == s.samples[i].rotations);  // replayed bit for bit
    CHECK(back->effector_tracks[i] == s.effector_tracks[i]);
  }
  // On demand: a replayed sample is the built one, with its track.
  auto lazy = decode_space(bytes, "grab.space", DenseSamples::OnDemand);
  REQUIRE(lazy);
  const Eigen::VectorXd p = s.coords.row(s.sample_count() - 1).transpose() * 0.97;
  auto eager = synthesize(s, p);
  auto replayed = synthesize_replaying(*lazy, p);
  REQUIRE(eager);
  REQUIRE(replayed);
  CHECK(replayed->motion.rotations == eager->motion.rotations);

  // A version 4 file: the same payload without the trailing name.
  Space old = s;
  old.parameters.keep_effector = "";
  const std::string v5 = encode_space(old);
  const std::string payload =
      v5.substr(kSpaceFileHeaderBytes, v5.size() - kSpaceFileHeaderBytes - 4);
  auto v4 = decode_space(space_file_with_payload(payload, 4), "old.space");
  REQUIRE_MESSAGE(v4, v4.error());
  CHECK(v4->file_version == 4);
  CHECK(v4->parameters.keep_effector.empty());
  CHECK_FALSE(v4->effector.enabled());
  CHECK(v4->effector_tracks.empty());
  // A name the skeleton lacks is a corrupt file, said in one line.
  old.parameters.keep_effector = "Nose";
  CHECK(decode_space(encode_space(old), "bad.space").error() ==
        "bad.space: corrupt space file (keep effector: the skeleton has no joint named \"Nose\")");
}
