#include "core/motion/skeleton.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "core/motion/forward_kinematics.h"

namespace chaoreo {

std::string_view positionConventionName(PositionConvention c) {
  return c == PositionConvention::Additive ? "additive" : "replace";
}

int Skeleton::channelCount() const {
  int n = 0;
  for (const Joint& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}

std::optional<int> Skeleton::findJoint(std::string_view name) const {
  for (int i = 0; i < jointCount(); ++i) {
    if (joints[static_cast<std::size_t>(i)].name == name) return i;
  }
  return std::nullopt;
}

bool Skeleton::hasPositionChannels(int joint) const {
  const auto& ch = joints[static_cast<std::size_t>(joint)].channels;
  return std::any_of(ch.begin(), ch.end(), isPosition);
}

std::string Skeleton::endSiteName(int endSite) const {
  return joints[static_cast<std::size_t>(endSites[static_cast<std::size_t>(endSite)].joint)].name +
         "_End";
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> result;
  for (int i = 0; i < jointCount(); ++i) {
    if (joints[static_cast<std::size_t>(i)].parent == joint) result.push_back(i);
  }
  return result;
}

double Skeleton::restHeight() const {
  const WorldPose pose = forwardKinematics(*this, restPosture(*this));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  auto grow = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& p : pose.jointPositions) grow(p);
  for (const auto& p : pose.endSitePositions) grow(p);
  if (pose.jointPositions.empty()) return 0.0;
  return (hi - lo).maxCoeff();
}

std::optional<std::string> firstDifference(const Skeleton& a, const Skeleton& b) {
  if (a.jointCount() != b.jointCount()) {
    return fmt::format("{} joints vs {} joints", a.jointCount(), b.jointCount());
  }
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const Joint& ja = a.joints[i];
    const Joint& jb = b.joints[i];
    if (ja.name != jb.name) return fmt::format("joint {}: '{}' vs '{}'", i, ja.name, jb.name);
    if (ja.parent != jb.parent) return fmt::format("joint '{}': different parent", ja.name);
    if (ja.channels != jb.channels) return fmt::format("joint '{}': different channels", ja.name);
  }
  return std::nullopt;
}

}  // namespace chaoreo
