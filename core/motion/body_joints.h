// Which joints of a skeleton play which part, found from the data or by name: the topmost
// joint that moves (the body's root, under any static joints above it) and the right wrist.
#pragma once
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace manimo {

// The topmost joint that moves (Bandai: Hips under a static joint_Root): down the chain of
// single children from the root while a joint's transform is the same in every frame.
int moving_root_joint(const Motion& motion);

// The right wrist/hand joint by name (RightHand, RightWrist, R_Hand, rhand, Hand_R, hand.R...),
// or -1.
int right_wrist_joint(const Skeleton& skeleton);

}  // namespace manimo
