// reach_keeping_bend (two_bone_ik.h) written once over component arrays, so that it runs
// for all frames of a motion at once: each line is an Eigen array expression, two frames
// per instruction, and the special cases are selects instead of branches. A space that keeps
// an effector runs it for every frame of every synthesis (core/space/effector_blend.h); one
// frame at a time it was a third of a grab synthesis. The one-frame API instantiates it with
// 1 x 1 arrays, so both are the same arithmetic.
#pragma once
#include <Eigen/Core>

namespace manimo {

// Vectors and quaternions as one array per component: A is Eigen::ArrayXd (a value per
// frame) or Eigen::Array<double, 1, 1> (one).
template <class A>
struct Vec3s {
  A x, y, z;
};
template <class A>
struct Quats {
  A w, x, y, z;
};

namespace reach_detail {

template <class A>
A dot(const Vec3s<A>& a, const Vec3s<A>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class A>
Vec3s<A> cross(const Vec3s<A>& a, const Vec3s<A>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class A>
Vec3s<A> minus(const Vec3s<A>& a, const Vec3s<A>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
// q v q^-1 for unit q, as v + 2w (q.v x v) + 2 q.v x (q.v x v).
template <class A>
Vec3s<A> rotate(const Quats<A>& q, const Vec3s<A>& v) {
  const Vec3s<A> qv{q.x, q.y, q.z};
  Vec3s<A> t = cross(qv, v);
  t = {t.x + t.x, t.y + t.y, t.z + t.z};
  const Vec3s<A> u = cross(qv, t);
  return {v.x + q.w * t.x + u.x, v.y + q.w * t.y + u.y, v.z + q.w * t.z + u.z};
}
template <class A>
Vec3s<A> rotate_inverse(const Quats<A>& q, const Vec3s<A>& v) {
  return rotate(Quats<A>{q.w, -q.x, -q.y, -q.z}, v);
}
template <class A>
Quats<A> multiply(const Quats<A>& a, const Quats<A>& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
template <class A>
Quats<A> normalized(const Quats<A>& q) {
  const A inv = 1.0 / (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
  return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}
template <class A, class M>
Quats<A> select(const M& mask, const Quats<A>& a, const Quats<A>& b) {
  return {mask.select(a.w, b.w), mask.select(a.x, b.x), mask.select(a.y, b.y),
          mask.select(a.z, b.z)};
}
template <class A, class M>
Vec3s<A> select(const M& mask, const Vec3s<A>& a, const Vec3s<A>& b) {
  return {mask.select(a.x, b.x), mask.select(a.y, b.y), mask.select(a.z, b.z)};
}
// `q` or -q, whichever is nearer `previous` (quaternion signs stay continuous).
template <class A>
Quats<A> sign_like(const Quats<A>& q, const Quats<A>& previous) {
  const A dot4 = q.w * previous.w + q.x * previous.x + q.y * previous.y + q.z * previous.z;
  const A s = (dot4 < 0).select(A::Constant(q.w.size(), -1.0), A::Constant(q.w.size(), 1.0));
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

}  // namespace reach_detail

// For every frame i: moves the chain root S -> middle E -> end W onto goal by turning
// root_local and mid_local only, as reach_keeping_bend documents. `reached` (if given) is
// set per frame.
template <class A>
void reach_keeping_bend_frames(const Vec3s<A>& S, const Vec3s<A>& E, const Vec3s<A>& W,
                               const Quats<A>& above_world, const Quats<A>& root_world,
                               const Vec3s<A>& goal, Quats<A>& root_local, Quats<A>& mid_local,
                               Eigen::Array<bool, A::RowsAtCompileTime, 1>* reached = nullptr) {
  using namespace reach_detail;
  // Masks are evaluated arrays: an Eigen comparison kept as an expression would refer to
  // temporaries that are gone by the time it is read.
  using Mask = Eigen::Array<bool, A::RowsAtCompileTime, 1>;
  const Eigen::Index n = S.x.size();
  const A one = A::Ones(n), zero = A::Zero(n);
  const Vec3s<A> u = minus(S, E), v = minus(W, E), to_goal = minus(goal, S);
  const A upper = dot(u, u).sqrt(), lower = dot(v, v).sqrt();
  const A max_reach = upper + lower, min_reach = (upper - lower).abs();
  A d = dot(to_goal, to_goal).sqrt();
  if (reached) *reached = (d <= max_reach) && (d >= min_reach);
  d = d.max(min_reach + 1e-9).min(max_reach);
  // Elbow: the angle between its bones that puts the end at distance d from the root (law
  // of cosines), reached by turning about its own hinge. Sines and cosines throughout, no
  // inverse trigonometry.
  const A upper_lower = upper * lower;
  const A cos_new =
      ((upper * upper + lower * lower - d * d) / (2.0 * upper_lower)).max(-1.0).min(1.0);
  const A sin_new = (1.0 - cos_new * cos_new).sqrt();
  Vec3s<A> axis = cross(u, v);
  A axis_norm = dot(axis, axis).sqrt();
  const A cos_old = dot(u, v) / upper_lower, sin_old = axis_norm / upper_lower;
  {  // a straight chain bends toward the goal
    const Mask straight = axis_norm < 1e-9;
    const Vec3s<A> toward = cross(u, to_goal);
    axis = select(straight, toward, axis);
    axis_norm = straight.select(dot(toward, toward).sqrt(), axis_norm);
  }
  const Mask bends = axis_norm > 1e-12;
  // The turn new - old as (cos, sin), then its half angle.
  const A cos_turn = cos_new * cos_old + sin_new * sin_old;
  const A sin_turn = sin_new * cos_old - cos_new * sin_old;
  A c_half = (0.5 * (1.0 + cos_turn)).max(0.0).sqrt();
  const A s_far = (0.5 * (1.0 - cos_turn)).max(0.0).sqrt();  // |sin| of a half turn near pi
  A s_half =
      (c_half > 1e-6).select(sin_turn / (2.0 * c_half), (sin_turn < 0).select(-s_far, s_far));
  const A half_norm = (c_half * c_half + s_half * s_half).sqrt();  // keep it a unit quaternion
  c_half /= half_norm, s_half /= half_norm;
  const A inv_axis = bends.select(1.0 / axis_norm, zero);
  const Vec3s<A> hinge{axis.x * inv_axis, axis.y * inv_axis, axis.z * inv_axis};
  const Quats<A> r_mid{c_half, s_half * hinge.x, s_half * hinge.y, s_half * hinge.z};
  const Vec3s<A> turned = rotate(r_mid, v);
  const Vec3s<A> bent =
      select(bends, Vec3s<A>{E.x + turned.x - S.x, E.y + turned.y - S.y, E.z + turned.z - S.z},
             minus(W, S));
  const Vec3s<A> hinge_local = rotate_inverse(root_world, hinge);  // in the root's frame
  const Quats<A> identity{one, zero, zero, zero};
  const Quats<A> r_mid_local = select(
      bends,
      Quats<A>{c_half, s_half * hinge_local.x, s_half * hinge_local.y, s_half * hinge_local.z},
      identity);
  // Root: the smallest rotation taking the bent chain's end direction onto the goal's
  // (none when the two are opposite: the chain is never turned around), in its parent's
  // frame: half the angle as (|a||b| + a.b, a x b), normalised.
  const Vec3s<A> c = cross(bent, to_goal);
  const A scale = dot(bent, bent).sqrt() * dot(to_goal, to_goal).sqrt();
  const Mask swings = dot(c, c).sqrt() >= 1e-12 * scale.max(1.0);
  const Vec3s<A> c_local = rotate_inverse(above_world, c);
  const Quats<A> r_root_local = select(
      swings, normalized(Quats<A>{scale + dot(bent, to_goal), c_local.x, c_local.y, c_local.z}),
      identity);
  // World turns as local ones: the root turns in its parent's frame, the middle joint in the
  // root's (before the root's own turn, which carries it along). Each keeps its sign
  // continuous with the quaternion it replaces.
  root_local = sign_like(normalized(multiply(r_root_local, root_local)), root_local);
  mid_local = sign_like(normalized(multiply(r_mid_local, mid_local)), mid_local);
}

}  // namespace manimo
