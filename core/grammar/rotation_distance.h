#pragma once
// Sign-invariant distances between unit quaternions: q and -q are the same rotation, so every
// comparison in the grammar goes through these (docs/grammar.md).

#include <Eigen/Geometry>

namespace chaoreo {

// 1 - |p.q|, in [0, 1]: 0 for the same rotation. The k-means metric of the vocabulary learner.
double rotationDistance(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q);

// Geodesic angle between the two rotations, 2 acos |p.q|, in radians, in [0, pi].
double geodesicAngle(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q);

// The representative with w >= 0 (ties at w == 0 broken by the first non-zero of x, y, z being
// positive), normalised. Canonical forms of q and -q are equal.
Eigen::Quaterniond canonicalQuaternion(const Eigen::Quaterniond& q);

}  // namespace chaoreo
