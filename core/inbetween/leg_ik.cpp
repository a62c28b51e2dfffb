#include "core/inbetween/leg_ik.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "core/motion/forward_kinematics.h"

namespace chaoreo {

namespace {

std::string lowered(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

}  // namespace

std::vector<LegChain> findLegChains(const Skeleton& skeleton) {
  std::vector<LegChain> chains;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    const std::string name = lowered(skeleton.joints[j].name);
    const bool foot = name.find("foot") != std::string::npos || name.find("ankle") != std::string::npos;
    const bool helper = name.find("toe") != std::string::npos ||
                        name.find("twist") != std::string::npos ||
                        name.find("share") != std::string::npos;
    if (!foot || helper) continue;
    const int knee = skeleton.joints[j].parent;
    if (knee < 0) continue;
    const int hip = skeleton.joints[knee].parent;
    if (hip < 0) continue;
    chains.push_back({hip, knee, j});
  }
  return chains;
}

bool solveLegIk(const Skeleton& skeleton, const LegChain& chain, const Eigen::Vector3d& target,
                Posture& posture) {
  const WorldPose pose = forwardKinematics(skeleton, posture);
  const Eigen::Vector3d a = pose.jointPositions[chain.hip];
  const Eigen::Vector3d b = pose.jointPositions[chain.knee];
  const Eigen::Vector3d c = pose.jointPositions[chain.ankle];
  const double upper = (b - a).norm();
  const double lower = (c - b).norm();
  if (upper < 1e-9 || lower < 1e-9) return false;
  const double eps = 1e-6 * (upper + lower);
  const double reach = std::clamp((target - a).norm(), std::abs(upper - lower) + eps, upper + lower - eps);

  Eigen::Vector3d axis = (c - a).cross(b - a);
  if (axis.norm() < 1e-9 * upper * lower) {
    // A straight leg: bend about the axis the hip's own x points along (knees bend about the
    // hip's side axis in BVH rest poses), unless no bend is needed.
    if (std::abs(reach - (c - a).norm()) < eps * 10) axis = Eigen::Vector3d::Zero();
    else axis = pose.jointRotations[chain.hip] * Eigen::Vector3d::UnitX();
  }
  Eigen::Quaterniond hipTurn = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond kneeTurn = Eigen::Quaterniond::Identity();
  if (axis.norm() > 0.0) {
    axis.normalize();
    const double hipAngleNow = angleBetween(c - a, b - a);
    const double kneeAngleNow = angleBetween(a - b, c - b);
    const double hipAngle = std::acos(std::clamp(
        (lower * lower - upper * upper - reach * reach) / (-2.0 * upper * reach), -1.0, 1.0));
    const double kneeAngle = std::acos(std::clamp(
        (reach * reach - upper * upper - lower * lower) / (-2.0 * upper * lower), -1.0, 1.0));
    hipTurn = Eigen::AngleAxisd(hipAngle - hipAngleNow, axis);
    kneeTurn = Eigen::AngleAxisd(kneeAngle - kneeAngleNow, axis);
  }
  // Where the ankle lands after bending, then swing the whole leg onto the target.
  const Eigen::Vector3d kneeAfter = a + hipTurn * (b - a);
  const Eigen::Vector3d ankleAfter = kneeAfter + hipTurn * kneeTurn * (c - b);
  const Eigen::Quaterniond swing = Eigen::Quaterniond::FromTwoVectors(ankleAfter - a, target - a);

  const int hipParent = skeleton.joints[chain.hip].parent;
  const Eigen::Quaterniond parentWorld =
      hipParent >= 0 ? pose.jointRotations[hipParent] : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond hipWorld = (swing * hipTurn * pose.jointRotations[chain.hip]).normalized();
  const Eigen::Quaterniond kneeWorld =
      (swing * hipTurn * kneeTurn * pose.jointRotations[chain.knee]).normalized();
  // Keep each local rotation on the same side (sign) as before, so tracks stay sign-continuous.
  const auto keepSign = [&](int joint, Eigen::Quaterniond q) {
    q.normalize();
    if (q.dot(posture.rotations[joint]) < 0.0) q.coeffs() = -q.coeffs();
    posture.rotations[joint] = q;
  };
  keepSign(chain.hip, parentWorld.conjugate() * hipWorld);
  keepSign(chain.knee, hipWorld.conjugate() * kneeWorld);
  keepSign(chain.ankle, kneeWorld.conjugate() * pose.jointRotations[chain.ankle]);
  return true;
}

int pinPlantedFeet(const Skeleton& skeleton, Motion& motion, const Gap& gap, double tolerance) {
  const std::vector<LegChain> chains = findLegChains(skeleton);
  if (chains.empty() || gap.length() <= 0) return 0;
  const WorldPose first = forwardKinematics(skeleton, motion.posture(skeleton, gap.before));
  const WorldPose last = forwardKinematics(skeleton, motion.posture(skeleton, gap.after));
  int pinned = 0;
  for (const LegChain& chain : chains) {
    const Eigen::Vector3d from = first.jointPositions[chain.ankle];
    const Eigen::Vector3d to = last.jointPositions[chain.ankle];
    if ((to - from).norm() > tolerance) continue;
    ++pinned;
    for (int f = gap.before + 1; f < gap.after; ++f) {
      Posture posture = motion.posture(skeleton, f);
      const Eigen::Vector3d target = from + gap.weight(f) * (to - from);
      if (solveLegIk(skeleton, chain, target, posture)) motion.setPosture(f, posture);
    }
  }
  return pinned;
}

}  // namespace chaoreo
