#include "core/variation/posture_distance.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace chaoreo {

PostureDistance::PostureDistance(const Clip& clip, PostureDistanceSettings settings)
    : clip_(clip), settings_(settings), cache_(static_cast<std::size_t>(clip.motion.frameCount())) {
  const double height = clip.skeleton.restHeight();
  scale_ = height > 0.0 ? 1.0 / height : 1.0;
}

const std::vector<Eigen::Vector3d>& PostureDistance::centredPositions(int frame) {
  auto& cached = cache_[static_cast<std::size_t>(frame)];
  if (!cached.empty() || clip_.skeleton.jointCount() == 0) return cached;
  // forwardKinematics' joint loop, written here to read the motion in place and reuse two
  // buffers (a Posture and a WorldPose per frame were most of the scoring's allocations);
  // same expressions, so the same positions bit for bit.
  const Skeleton& skeleton = clip_.skeleton;
  const std::size_t n = skeleton.joints.size();
  positions_.resize(n);
  rotations_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int joint = static_cast<int>(j);
    const int parent = skeleton.joints[j].parent;
    const Eigen::Vector3d translation = clip_.motion.localTranslation(skeleton, joint, frame);
    const Eigen::Quaterniond& rotation = clip_.motion.rotation(joint, frame);
    if (parent < 0) {
      positions_[j] = translation;
      rotations_[j] = rotation;
    } else {
      const Eigen::Quaterniond& parentRotation = rotations_[static_cast<std::size_t>(parent)];
      positions_[j] = positions_[static_cast<std::size_t>(parent)] + parentRotation * translation;
      rotations_[j] = parentRotation * rotation;
    }
  }
  const Eigen::Vector3d root = positions_.front();
  cached.reserve(n);
  for (const auto& p : positions_) cached.emplace_back(p.x() - root.x(), p.y(), p.z() - root.z());
  return cached;
}

PostureDifference PostureDistance::between(int frameA, int frameB) {
  assert(frameA >= 0 && frameA < clip_.motion.frameCount());
  assert(frameB >= 0 && frameB < clip_.motion.frameCount());
  PostureDifference d;
  const int joints = clip_.skeleton.jointCount();
  if (joints == 0 || frameA == frameB) return d;
  const auto& a = centredPositions(frameA);
  const auto& b = centredPositions(frameB);

  // Yaw theta rotating b onto a minimises sum |a - R_y(theta) b|^2. With R_y(theta) mapping
  // (x, z) to (x cos + z sin, -x sin + z cos), the optimum is atan2(sum(a.x b.z - a.z b.x),
  // sum(a.x b.x + a.z b.z)).
  double cosSum = 0.0;
  double sinSum = 0.0;
  for (int j = 0; j < joints; ++j) {
    cosSum += a[j].x() * b[j].x() + a[j].z() * b[j].z();
    sinSum += a[j].x() * b[j].z() - a[j].z() * b[j].x();
  }
  const double theta = std::atan2(sinSum, cosSum);
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  double squared = 0.0;
  for (int j = 0; j < joints; ++j) {
    const Eigen::Vector3d rotated(b[j].x() * c + b[j].z() * s, b[j].y(),
                                  -b[j].x() * s + b[j].z() * c);
    squared += (a[j] - rotated).squaredNorm();
  }
  d.positionTerm = std::sqrt(squared / joints) * scale_;

  double angles = 0.0;
  for (int j = 1; j < joints; ++j) {
    // The angle of the relative rotation, via atan2 (acos of a dot product loses half the
    // digits near zero, exactly where consecutive frames sit).
    const Eigen::Quaterniond relative =
        clip_.motion.rotation(j, frameA).conjugate() * clip_.motion.rotation(j, frameB);
    const double angle = 2.0 * std::atan2(relative.vec().norm(), std::abs(relative.w()));
    angles += angle * angle;
  }
  d.rotationTerm = joints > 1 ? std::sqrt(angles / (joints - 1)) : 0.0;
  d.score = d.positionTerm + settings_.rotationWeight * d.rotationTerm;
  return d;
}

}  // namespace chaoreo
