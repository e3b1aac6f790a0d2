// The effector-preserving blend, a property of a space built with `--keep-effector JOINT`
// (SpaceParameters::keep_effector). Eq. (5) blends joint rotations, so the end of a limb
// follows an arc between its sources, not the chord: two reaches 60 cm apart in front of
// the body blend to a hand several centimetres further forward than either (docs/control.md).
// A space that keeps an effector makes every motion (dense samples, hole fillers, replays,
// synthesis) by eq. (5) and then this pass: per frame, the effector goes to the weighted
// mean of its sources' positions in the body frame (what a blend of positions gives: inside
// the sources' hull), by two-bone IK on the limb above it that keeps the blended motion's
// own bend plane (core/motion/two_bone_ik.h reach_keeping_bend), so nothing pops.
//
// The body frame of frame f: origin on the floor below the body root, +Z the root's heading
// in that frame, +Y up (the frame of core/control/quantities.h, per frame). The sources'
// trajectories in it are computed once per sample (Space::effector_tracks).
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/motion/motion.h"
#include "core/motion/motion_blend.h"

namespace manimo {

// The joints the pass reads and turns: `path` runs from the skeleton's root down to the
// effector (its last three: the limb's root, middle and end joint).
struct EffectorChain {
  std::vector<int> path;
  int body_root = 0;
  Eigen::Vector3d forward_local = Eigen::Vector3d::UnitZ();

  bool enabled() const { return path.size() >= 3; }
  int effector() const { return path.empty() ? -1 : path.back(); }
};

// The chain of the joint named `joint` (exact name) in `skeleton`, below `body`. "" gives
// a disabled chain (eqs. (4)-(5) alone). Errors: no such joint; a joint with fewer than two
// joints between it and the body root.
Result<EffectorChain> effector_chain(const Skeleton& skeleton, const BodyRoot& body,
                                     const std::string& joint);

// One motion's effector position per frame, in each frame's body frame (cm).
using EffectorTrack = std::vector<Eigen::Vector3d>;
EffectorTrack effector_track(const Motion& motion, const EffectorChain& chain);

// After out = blend_motions(sources, weights): moves out's effector onto sum_i w_i
// tracks[i] (weights normalised here), frame by frame. Only the limb's two local
// rotations change. Does nothing for a disabled chain or a single source.
void keep_effector(const EffectorChain& chain, const std::vector<const EffectorTrack*>& tracks,
                   const std::vector<double>& weights, Motion& out);

// blend_motions() followed by keep_effector(); `tracks` may be empty (then the sources'
// tracks are computed here) and `root_tracks` as blend_motions() takes them.
void blend_keeping_effector(const std::vector<const Motion*>& sources,
                            const std::vector<double>& weights, const BodyRoot& body,
                            const EffectorChain& chain,
                            const std::vector<const EffectorTrack*>& tracks, Motion& out,
                            const std::vector<const RootMotion*>& root_tracks = {});

// The same for a space's own samples.
struct Space;
// Resolves space.effector from space.parameters.keep_effector (errors as effector_chain)
// and computes the tracks (update_effector_tracks).
Status prepare_effector(Space& space);
// Fills space.effector_tracks (one per sample; empty for a pending one) for the ready
// samples that have none; clears them when the space keeps no effector.
void update_effector_tracks(Space& space);
// keep_effector() on `out`, a blend of the space's samples `sources` with `weights`: the
// stored tracks where there are, computed here otherwise. Nothing when the space keeps none.
void keep_space_effector(const Space& space, const std::vector<int>& sources,
                         const std::vector<double>& weights, Motion& out);
// The space's blend of its samples: eq. (5) (blend_motions), then keep_space_effector().
void blend_space_samples(const Space& space, const std::vector<int>& sources,
                         const std::vector<double>& weights, Motion& out,
                         const std::vector<const RootMotion*>& root_tracks = {});

}  // namespace manimo
