#pragma once
// Euler angles <-> quaternions for the per-joint channel orders BVH uses.
// Convention (docs/algorithms.md §1): for rotation channels a b c in file order,
// q = q_a * q_b * q_c (Hamilton product, intrinsic rotations), angles in degrees.

#include <Eigen/Geometry>
#include <array>
#include <span>

#include "core/motion/channel.h"

namespace chaoreo {

// The rotation of `axis` (0 = X, 1 = Y, 2 = Z) by `degrees`.
Eigen::Quaterniond axisRotation(int axis, double degrees);

// Composes rotations about `axes` (in channel order) by `degrees`; axes.size() == degrees.size().
Eigen::Quaterniond eulerToQuaternion(std::span<const int> axes, std::span<const double> degrees);

// Decomposes q into three angles about `axes` (a permutation of 0,1,2) such that
// eulerToQuaternion(axes, result) == q. Of the equivalent solutions (±360°, and the
// "flipped" one), returns the one closest to `near` so that curves stay continuous.
std::array<double, 3> quaternionToEuler(const Eigen::Quaterniond& q, std::span<const int, 3> axes,
                                        const std::array<double, 3>& near = {0, 0, 0});

}  // namespace chaoreo
