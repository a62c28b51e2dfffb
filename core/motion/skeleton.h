#pragma once
// The static part of a character: joints in depth-first order (parents before children),
// their rest offsets, the channel layout each joint had in its source file, and end sites.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/channel.h"

namespace chaoreo {

// How position channels relate to a joint's OFFSET. Readers disagree (see docs/bvh.md):
// Blender replaces the offset by the channel values, three.js adds them to it.
enum class PositionConvention { Additive, Replace };
std::string_view positionConventionName(PositionConvention c);

struct Joint {
  std::string name;
  int parent = -1;                                // index into Skeleton::joints; -1 for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // rest translation relative to the parent
  std::vector<Channel> channels;                  // in source order
};

// The tip of a leaf joint ("End Site" in BVH). Has no channels.
struct EndSite {
  int joint = -1;  // the joint this site hangs from
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

struct Skeleton {
  std::vector<Joint> joints;
  std::vector<EndSite> endSites;
  PositionConvention positionConvention = PositionConvention::Additive;

  int jointCount() const { return static_cast<int>(joints.size()); }
  int channelCount() const;
  // Index of the joint called `name`, or nullopt.
  std::optional<int> findJoint(std::string_view name) const;
  bool hasPositionChannels(int joint) const;
  // Name under which an end site is reported: "<joint>_End".
  std::string endSiteName(int endSite) const;
  // Children of `joint`, in order.
  std::vector<int> children(int joint) const;
  // Distance from the lowest to the highest rest-pose point (joints and end sites) along the
  // axis of greatest extent; used to express tolerances relative to body size.
  double restHeight() const;
};

// Returns a description of the first difference ("joint 3: 'lShldr' vs 'lShoulder'"), or
// nullopt when both have the same joints, parents and channel layouts.
std::optional<std::string> firstDifference(const Skeleton& a, const Skeleton& b);

}  // namespace chaoreo
