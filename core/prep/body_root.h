// Choosing the body root of a set by majority, and repairing a clip that disagrees. A set's
// body root is the joint that carries the body's translation and heading (Bandai: Hips under
// a static joint_Root). Taking the topmost joint that moves in *any* clip lets one odd clip
// (its translation on the static top joint) move the body root of the whole set, and the
// blends of every clip then carry a joint that should be static; so each clip votes with
// its own topmost moving joint and the most common one wins (the topmost on a tie).
#pragma once
#include <string>
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

struct BodyRootVote {
  int body_root = 0;
  std::vector<int> per_clip;  // each clip's own topmost moving joint
};
BodyRootVote vote_body_root(const std::vector<const Motion*>& motions);

// Moves the motion of the joints above `body_root` into it, keeping every frame's world pose:
// the joints above take their rest transform (identity rotation, their offset) and the body
// root's local transform absorbs the difference. True when anything changed.
bool fold_into_body_root(Motion& motion, int body_root);

}  // namespace manimo
