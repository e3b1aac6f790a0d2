#include "core/prep/body_root.h"

#include <map>

#include "core/prep/common_frame.h"

namespace manimo {

BodyRootVote vote_body_root(const std::vector<const Motion*>& motions) {
  BodyRootVote vote;
  if (motions.empty()) return vote;
  std::map<int, int> count;
  for (const Motion* m : motions) {
    vote.per_clip.push_back(find_body_root({m}));
    ++count[vote.per_clip.back()];
  }
  const Skeleton& s = motions[0]->skeleton();
  int best = vote.per_clip[0];
  for (const auto& [joint, n] : count)
    if (n > count[best] || (n == count[best] && s.depth(joint) < s.depth(best))) best = joint;
  vote.body_root = best;
  return vote;
}

bool fold_into_body_root(Motion& m, int body_root) {
  const Skeleton& s = m.skeleton();
  std::vector<int> chain;  // the joints above the body root, topmost first
  for (int p = s.joints[body_root].parent; p >= 0; p = s.joints[p].parent)
    chain.insert(chain.begin(), p);
  if (chain.empty()) return false;
  bool changed = false;
  for (int f = 0; f < m.frame_count; ++f) {
    // World transform of the chain in this frame and at rest.
    Eigen::Quaterniond rot = Eigen::Quaterniond::Identity(), rest_rot = rot;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero(), rest_pos = pos;
    for (int j : chain) {
      pos += rot * m.translation(f, j);
      rot = (rot * m.rotation(f, j)).normalized();
      rest_pos += rest_rot * s.joints[j].offset;
    }
    // The body root's world transform stays: rest * local' = actual * local.
    const Eigen::Quaterniond world_rot = rot * m.rotation(f, body_root);
    const Eigen::Vector3d world_pos = pos + rot * m.translation(f, body_root);
    const Eigen::Quaterniond local_rot = (rest_rot.conjugate() * world_rot).normalized();
    const Eigen::Vector3d local_pos = rest_rot.conjugate() * (world_pos - rest_pos);
    for (int j : chain) {
      if ((m.translation(f, j) - s.joints[j].offset).norm() > 1e-9 ||
          1.0 - std::abs(m.rotation(f, j).w()) > 1e-12)
        changed = true;
      m.rotation(f, j) = Eigen::Quaterniond::Identity();
      m.translation(f, j) = s.joints[j].offset;
    }
    m.rotation(f, body_root) = local_rot;
    m.translation(f, body_root) = local_pos;
  }
  return changed;
}

}  // namespace manimo
