#include "core/motion/motion_hierarchies.h"

namespace manimo {

namespace {

// Membership of every joint in the hierarchy under `root` (parents come first).
std::vector<char> members(const Skeleton& sk, int root) {
  std::vector<char> in(sk.joints.size(), 0);
  in[root] = 1;
  for (int j = root + 1; j < sk.joint_count(); ++j)
    if (sk.joints[j].parent >= 0 && in[sk.joints[j].parent]) in[j] = 1;
  return in;
}

}  // namespace

std::vector<int> hierarchy_roots(const Skeleton& skeleton) {
  std::vector<int> roots;
  for (int j = 0; j < skeleton.joint_count(); ++j)
    if (skeleton.joints[j].parent < 0) roots.push_back(j);
  return roots;
}

Motion extract_hierarchy(const Motion& motion, int root) {
  const Skeleton& sk = motion.skeleton();
  const std::vector<char> in = members(sk, root);
  std::vector<int> new_index(sk.joints.size(), -1);
  std::vector<int> kept;
  Motion out;
  out.frame_time_s = motion.frame_time_s;
  out.frame_count = motion.frame_count;
  Skeleton out_skeleton;
  for (int j = 0; j < sk.joint_count(); ++j) {
    if (!in[j]) continue;
    new_index[j] = static_cast<int>(kept.size());
    kept.push_back(j);
    Joint joint = sk.joints[j];
    joint.parent = j == root ? -1 : new_index[joint.parent];
    out_skeleton.joints.push_back(std::move(joint));
  }
  out.set_skeleton(std::move(out_skeleton));
  out.rotations.reserve(kept.size() * motion.frame_count);
  out.translations.reserve(kept.size() * motion.frame_count);
  for (int f = 0; f < motion.frame_count; ++f)
    for (int j : kept) {
      out.rotations.push_back(motion.rotation(f, j));
      out.translations.push_back(motion.translation(f, j));
    }
  return out;
}

int most_animated_hierarchy(const Motion& motion) {
  const Skeleton& sk = motion.skeleton();
  const std::vector<int> roots = hierarchy_roots(sk);
  if (roots.empty()) return 0;
  int best = roots[0];
  long long best_moving = -1, best_size = -1;
  for (int root : roots) {
    const std::vector<char> in = members(sk, root);
    long long moving = 0, size = 0;
    for (int j = 0; j < sk.joint_count(); ++j) {
      if (!in[j]) continue;
      ++size;
      for (int f = 1; f < motion.frame_count; ++f) {
        if (motion.rotation(f, j).angularDistance(motion.rotation(0, j)) > 1e-9) ++moving;
        if ((motion.translation(f, j) - motion.translation(0, j)).norm() > 1e-9) ++moving;
      }
    }
    if (moving > best_moving || (moving == best_moving && size > best_size)) {
      best = root;
      best_moving = moving;
      best_size = size;
    }
  }
  return best;
}

}  // namespace manimo
