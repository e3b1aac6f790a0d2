#include "core/space/sample_root_tracks.h"

namespace manimo {

namespace {
bool current(const RootMotion& track, const Motion& sample) {
  return track.frame_count() == sample.frame_count && !track.tilt.empty();
}
}  // namespace

void update_root_tracks(Space& space) {
  const BodyRoot body = space.body();
  space.root_tracks.resize(space.samples.size());
  for (int i = 0; i < space.sample_count(); ++i) {
    const Motion& m = space.samples[i];
    if (space.sample_ready(i) && m.frame_count > 0 && !current(space.root_tracks[i], m))
      space.root_tracks[i] = root_motion_of(m, body.joint, body.forward_local);
  }
}

const RootMotion* cached_root_track(const Space& space, int i) {
  if (i < 0 || static_cast<size_t>(i) >= space.root_tracks.size() || !space.sample_ready(i))
    return nullptr;
  const RootMotion& t = space.root_tracks[i];
  return current(t, space.samples[i]) ? &t : nullptr;
}

}  // namespace manimo
