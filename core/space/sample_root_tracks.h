// Each sample's body-root track (root_motion_of, core/motion/root_motion.h), made once per
// sample and kept in Space::root_tracks: every blend needs its sources' tracks, and deriving
// them from the motions on each call (a world transform, a heading and two rotations per
// frame and source) was about a third of a synthesis.
#pragma once
#include "core/motion/root_motion.h"
#include "core/space/space.h"

namespace manimo {

// Makes space.root_tracks[i] for every ready sample whose track is missing or out of date
// (its frame count is not its sample's, as for a pending sample replayed since), keeps the
// others, and drops the tracks of samples no longer there. Pending samples get none.
void update_root_tracks(Space& space);

// space.root_tracks[i] when it is there and current (its frame count is sample i's),
// else nullptr: the caller derives the track from the motion.
const RootMotion* cached_root_track(const Space& space, int i);

}  // namespace manimo
