#include "core/space/effector_blend.h"

#include <algorithm>
#include <cmath>

#include "core/base/parallel_for.h"
#include "core/motion/reach_frames.h"
#include "core/space/space.h"

namespace manimo {

namespace {

// The pass works on blocks of this many frames at once: fixed-size arrays, so every
// expression of reach_keeping_bend_frames runs on the stack, two frames per instruction.
constexpr int kBlock = 8;
using Block = Eigen::Array<double, kBlock, 1>;
using Vecs = Vec3s<Block>;
using Rots = Quats<Block>;

// Frame `first + i` for lane i of a block; past the motion's end, its last frame again (those
// lanes are computed and dropped).
int frame_of(const Motion& m, int first, int i) { return std::min(first + i, m.frame_count - 1); }

Rots gather_rotations(const Motion& m, int joint, int first) {
  Rots q;
  for (int i = 0; i < kBlock; ++i) {
    const Eigen::Quaterniond& r = m.rotation(frame_of(m, first, i), joint);
    q.w[i] = r.w(), q.x[i] = r.x(), q.y[i] = r.y(), q.z[i] = r.z();
  }
  return q;
}
void scatter_rotations(const Rots& q, int joint, int first, Motion& m) {
  for (int i = 0; i < kBlock && first + i < m.frame_count; ++i)
    m.rotation(first + i, joint) = Eigen::Quaterniond(q.w[i], q.x[i], q.y[i], q.z[i]);
}
Vecs gather_translations(const Motion& m, int joint, int first) {
  Vecs t;
  for (int i = 0; i < kBlock; ++i) {
    const Eigen::Vector3d& v = m.translation(frame_of(m, first, i), joint);
    t.x[i] = v.x(), t.y[i] = v.y(), t.z[i] = v.z();
  }
  return t;
}

// World positions and orientations along the chain's path for one block of frames: what
// the pass reads (the body root's, the limb root's parent's and the limb's three joints').
struct ChainBlock {
  Vecs body_pos, root, mid, end;
  Rots body_rot, above, root_world;

  ChainBlock(const Motion& m, const EffectorChain& c, int root_at, int first) {
    using namespace reach_detail;
    const int n = static_cast<int>(c.path.size());
    Vecs p = gather_translations(m, c.path[0], first);
    Rots r = gather_rotations(m, c.path[0], first);
    for (int k = 0; k < n; ++k) {
      if (k > 0) {
        const Vecs step = rotate(r, gather_translations(m, c.path[k], first));
        p = {p.x + step.x, p.y + step.y, p.z + step.z};
        if (k + 1 < n) r = multiply(r, gather_rotations(m, c.path[k], first));  // not the end's
      }
      if (k == root_at) body_pos = p, body_rot = r;
      if (k == n - 4) above = r;
      if (k == n - 3) root = p, root_world = r;
      if (k == n - 2) mid = p;
      if (k == n - 1) end = p;
    }
  }
};

// The body frame of each frame of a block: the floor point below the body root and the
// heading's sine and cosine (forward = (sin h, 0, cos h)).
struct BasisBlock {
  Block origin_x, origin_z, s, c;

  BasisBlock(const ChainBlock& chain, const Eigen::Vector3d& forward_local) {
    const Vecs local{Block::Constant(forward_local.x()), Block::Constant(forward_local.y()),
                     Block::Constant(forward_local.z())};
    const Vecs f = reach_detail::rotate(chain.body_rot, local);
    const Block len = (f.x * f.x + f.z * f.z).sqrt();
    const Eigen::Array<bool, kBlock, 1> turns = len > 1e-12;
    s = turns.select(f.x / len, Block::Zero());
    c = turns.select(f.z / len, Block::Ones());
    origin_x = chain.body_pos.x, origin_z = chain.body_pos.z;
  }
  Vecs to_body(const Vecs& w) const {
    const Block dx = w.x - origin_x, dz = w.z - origin_z;
    return {dx * c - dz * s, w.y, dx * s + dz * c};
  }
  Vecs to_world(const Vecs& b) const {
    return {origin_x + b.x * c + b.z * s, b.y, origin_z - b.x * s + b.z * c};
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
  for (int first = 0; first < m.frame_count; first += kBlock) {
    const ChainBlock chain(m, c, root_at, first);
    const Vecs body = BasisBlock(chain, c.forward_local).to_body(chain.end);
    for (int i = 0; i < kBlock && first + i < m.frame_count; ++i)
      t[first + i] = Eigen::Vector3d(body.x[i], body.y[i], body.z[i]);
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
  std::vector<double> w(k);
  for (int i = 0; i < k; ++i) w[i] = weights[i] / total;
  for (int first = 0; first < out.frame_count; first += kBlock) {
    Vecs goal_body{Block::Zero(), Block::Zero(), Block::Zero()};
    for (int f = 0; f < kBlock; ++f) {
      const int frame = frame_of(out, first, f);
      for (int i = 0; i < k; ++i) {
        const Eigen::Vector3d& p = (*tracks[i])[frame];
        goal_body.x[f] += w[i] * p.x(), goal_body.y[f] += w[i] * p.y(),
            goal_body.z[f] += w[i] * p.z();
      }
    }
    const ChainBlock chain(out, c, root_at, first);
    const Vecs goal = BasisBlock(chain, c.forward_local).to_world(goal_body);
    Rots root_local = gather_rotations(out, shoulder, first);
    Rots mid_local = gather_rotations(out, elbow, first);
    reach_keeping_bend_frames(chain.root, chain.mid, chain.end, chain.above, chain.root_world, goal,
                              root_local, mid_local);
    scatter_rotations(root_local, shoulder, first, out);
    scatter_rotations(mid_local, elbow, first, out);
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
