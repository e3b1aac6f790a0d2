// Motions whose skeleton holds several hierarchies (a BVH file with more than one ROOT, a
// scene with a figure and a prop): finding them, and cutting one out as a motion of its own.
#pragma once
#include <vector>

#include "core/motion/motion.h"

namespace manimo {

// Joints without a parent, in file order (joints[0] is always the first).
std::vector<int> hierarchy_roots(const Skeleton& skeleton);

// The hierarchy under `root` (its joints in file order, re-indexed) with its motion.
Motion extract_hierarchy(const Motion& motion, int root);

// The root whose hierarchy moves the most: the number of (frame, joint) values that differ
// from the first frame's; ties go to the larger hierarchy, then the earlier one.
int most_animated_hierarchy(const Motion& motion);

}  // namespace manimo
