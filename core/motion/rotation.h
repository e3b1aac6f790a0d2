// Conversions between BVH Euler channels and quaternions. A BVH joint's rotation is the
// product of its rotation channels' elementary rotations in file order: for channels
// "Zrotation Xrotation Yrotation", R = Rz(z) * Rx(x) * Ry(y). Angles in degrees.
#pragma once
#include <Eigen/Geometry>
#include <array>

namespace manimo {

// axes: the rotation channels' axes in file order (0 = X, 1 = Y, 2 = Z), three distinct.
Eigen::Quaterniond euler_to_quat(const std::array<int, 3>& axes,
                                 const std::array<double, 3>& degrees);

// The Euler angles (degrees, in the same axis order) of q, chosen among the equivalent
// solutions (and the 360-degree shifts of each angle) to be closest to `previous`, so a
// sequence of frames has no jumps. Near gimbal lock the split between the first and last
// angle follows `previous`.
std::array<double, 3> quat_to_euler(const std::array<int, 3>& axes, const Eigen::Quaterniond& q,
                                    const std::array<double, 3>& previous);

// Rotation logarithm (axis * angle, radians) with the shorter-path convention, and back.
Eigen::Vector3d quat_log(const Eigen::Quaterniond& q);
Eigen::Quaterniond quat_exp(const Eigen::Vector3d& v);

}  // namespace manimo
