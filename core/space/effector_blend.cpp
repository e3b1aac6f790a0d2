#include "core/space/effector_blend.h"

#include <algorithm>
#include <cmath>

#include "core/base/parallel_for.h"
#include "core/motion/two_bone_ik.h"
#include "core/space/space.h"

namespace manimo {

namespace {

// World positions and orientations along the chain's path, one frame at a time.
struct ChainPose {
  std::vector<Eigen::Vector3d> pos;
  std::vector<Eigen::Quaterniond> rot;

  void pose(const Motion& m, const EffectorChain& c, int frame) {
    const size_t n = c.path.size();
    pos.resize(n);
    rot.resize(n);
    for (size_t k = 0; k < n; ++k) {
      const int j = c.path[k];
      const Eigen::Quaterniond& r = m.rotation(frame, j);
      const Eigen::Vector3d& t = m.translation(frame, j);
      if (k == 0) {
        rot[k] = r, pos[k] = t;
      } else {
        pos[k] = pos[k - 1] + rot[k - 1] * t;
        rot[k] = rot[k - 1] * r;
      }
    }
  }
};

// The body frame of one frame: the floor point below the body root and the heading's
// sine and cosine (forward = (sin h, 0, cos h)).
struct FrameBasis {
  Eigen::Vector3d origin;
  double s = 0, c = 1;

  FrameBasis(const Eigen::Vector3d& root, const Eigen::Quaterniond& root_world,
             const Eigen::Vector3d& forward_local)
      : origin(root.x(), 0.0, root.z()) {
    const Eigen::Vector3d f = root_world * forward_local;
    const double len = std::hypot(f.x(), f.z());
    if (len > 1e-12) s = f.x() / len, c = f.z() / len;
  }
  Eigen::Vector3d to_body(const Eigen::Vector3d& w) const {
    const Eigen::Vector3d d = w - origin;
    return {d.x() * c - d.z() * s, d.y(), d.x() * s + d.z() * c};
  }
  Eigen::Vector3d to_world(const Eigen::Vector3d& b) const {
    return origin + Eigen::Vector3d(b.x() * c + b.z() * s, b.y(), -b.x() * s + b.z() * c);
  }
};

int path_index_of(const EffectorChain& c, int joint) {
  for (size_t k = 0; k < c.path.size(); ++k)
    if (c.path[k] == joint) return static_cast<int>(k);
  return -1;
}

}  // namespace

Result<EffectorChain> effector_chain(const Skeleton& skeleton, const BodyRoot& body,
                                     const std::string& joint) {
  EffectorChain c;
  c.body_root = body.joint;
  c.forward_local = body.forward_local;
  if (joint.empty()) return c;
  int e = -1;
  for (int j = 0; j < skeleton.joint_count(); ++j)
    if (skeleton.joints[j].name == joint) e = j;
  if (e < 0) return Error{"keep effector: the skeleton has no joint named \"" + joint + "\""};
  for (int j = e; j >= 0; j = skeleton.joints[j].parent) c.path.push_back(j);
  std::reverse(c.path.begin(), c.path.end());
  const int root_at = path_index_of(c, body.joint);
  if (root_at < 0)
    return Error{"keep effector: \"" + joint + "\" is not below the body root \"" +
                 skeleton.joints[body.joint].name + "\""};
  // The limb's root must lie below the body root: turning it must not move the body frame.
  if (static_cast<int>(c.path.size()) - 3 <= root_at)
    return Error{"keep effector: \"" + joint +
                 "\" needs two joints above it below the body root (a shoulder and an elbow)"};
  return c;
}

EffectorTrack effector_track(const Motion& m, const EffectorChain& c) {
  EffectorTrack t;
  if (!c.enabled()) return t;
  const int root_at = path_index_of(c, c.body_root);
  t.resize(static_cast<size_t>(m.frame_count));
  ChainPose p;
  for (int f = 0; f < m.frame_count; ++f) {
    p.pose(m, c, f);
    const FrameBasis basis(p.pos[root_at], p.rot[root_at], c.forward_local);
    t[f] = basis.to_body(p.pos.back());
  }
  return t;
}

void keep_effector(const EffectorChain& c, const std::vector<const EffectorTrack*>& tracks,
                   const std::vector<double>& weights, Motion& out) {
  if (!c.enabled() || tracks.size() < 2) return;
  double total = 0.0;
  for (double w : weights) total += w;
  if (!(total > 0.0)) return;
  const int k = static_cast<int>(tracks.size());
  // A weight of exactly 1 copies that motion (blend_motions): it keeps its own track already.
  for (int i = 0; i < k; ++i)
    if (weights[i] / total == 1.0) return;
  const int root_at = path_index_of(c, c.body_root);
  const int n = static_cast<int>(c.path.size());
  const int shoulder = c.path[n - 3], elbow = c.path[n - 2];
  ChainPose p;
  for (int f = 0; f < out.frame_count; ++f) {
    Eigen::Vector3d goal_body = Eigen::Vector3d::Zero();
    for (int i = 0; i < k; ++i) goal_body += (weights[i] / total) * (*tracks[i])[f];
    p.pose(out, c, f);
    const FrameBasis basis(p.pos[root_at], p.rot[root_at], c.forward_local);
    reach_keeping_bend(p.pos[n - 3], p.pos[n - 2], p.pos[n - 1], p.rot[n - 4], p.rot[n - 3],
                       basis.to_world(goal_body), out.rotation(f, shoulder),
                       out.rotation(f, elbow));
  }
}

void blend_keeping_effector(const std::vector<const Motion*>& sources,
                            const std::vector<double>& weights, const BodyRoot& body,
                            const EffectorChain& chain,
                            const std::vector<const EffectorTrack*>& tracks, Motion& out,
                            const std::vector<const RootMotion*>& root_tracks) {
  blend_motions(sources, weights, body, out, root_tracks);
  if (!chain.enabled() || sources.size() < 2) return;
  if (!tracks.empty()) return keep_effector(chain, tracks, weights, out);
  std::vector<EffectorTrack> own(sources.size());
  std::vector<const EffectorTrack*> use(sources.size());
  for (size_t i = 0; i < sources.size(); ++i) {
    own[i] = effector_track(*sources[i], chain);
    use[i] = &own[i];
  }
  keep_effector(chain, use, weights, out);
}

Status prepare_effector(Space& space) {
  space.effector_tracks.clear();
  Result<EffectorChain> chain =
      effector_chain(space.skeleton, space.body(), space.parameters.keep_effector);
  if (!chain) return Error{chain.error()};
  space.effector = std::move(*chain);
  update_effector_tracks(space);
  return ok_status();
}

void update_effector_tracks(Space& space) {
  if (!space.effector.enabled()) return space.effector_tracks.clear();
  space.effector_tracks.resize(space.samples.size());
  parallel_for(space.sample_count(), [&](int i) {
    if (space.effector_tracks[i].empty() && space.sample_ready(i) &&
        space.samples[i].frame_count > 0)
      space.effector_tracks[i] = effector_track(space.samples[i], space.effector);
  });
}

void keep_space_effector(const Space& space, const std::vector<int>& sources,
                         const std::vector<double>& weights, Motion& out) {
  if (!space.effector.enabled()) return;
  std::vector<EffectorTrack> own(sources.size());
  std::vector<const EffectorTrack*> use(sources.size());
  for (size_t i = 0; i < sources.size(); ++i) {
    const int s = sources[i];
    if (static_cast<size_t>(s) < space.effector_tracks.size() &&
        !space.effector_tracks[s].empty()) {
      use[i] = &space.effector_tracks[s];
    } else {
      own[i] = effector_track(space.samples[s], space.effector);
      use[i] = &own[i];
    }
  }
  keep_effector(space.effector, use, weights, out);
}

void blend_space_samples(const Space& space, const std::vector<int>& sources,
                         const std::vector<double>& weights, Motion& out,
                         const std::vector<const RootMotion*>& root_tracks) {
  std::vector<const Motion*> from(sources.size());
  for (size_t i = 0; i < sources.size(); ++i) from[i] = &space.samples[sources[i]];
  blend_motions(from, weights, space.body(), out, root_tracks);
  keep_space_effector(space, sources, weights, out);
}

}  // namespace manimo
