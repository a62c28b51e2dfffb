// sameSkeleton: same joints, order, parents and channels; offsets (bone lengths) may differ.

#include "core/motion/same_skeleton.h"

#include <gtest/gtest.h>

namespace chaoreo {
namespace {

Skeleton threeJoints() {
  Skeleton s;
  s.joints = {{"hip", -1, Eigen::Vector3d::Zero(), {Channel::Xposition, Channel::Zrotation}},
              {"knee", 0, Eigen::Vector3d(0, -1, 0), {Channel::Zrotation}},
              {"ankle", 1, Eigen::Vector3d(0, -1, 0), {Channel::Zrotation}}};
  return s;
}

TEST(SameSkeleton, OffsetsMayDiffer) {
  Skeleton taller = threeJoints();
  taller.joints[1].offset = Eigen::Vector3d(0, -1.2, 0);
  EXPECT_TRUE(sameSkeleton(threeJoints(), taller));
}

TEST(SameSkeleton, NamesParentsChannelsAndCountMustAgree) {
  Skeleton renamed = threeJoints();
  renamed.joints[2].name = "foot";
  EXPECT_FALSE(sameSkeleton(threeJoints(), renamed));
  Skeleton reparented = threeJoints();
  reparented.joints[2].parent = 0;
  EXPECT_FALSE(sameSkeleton(threeJoints(), reparented));
  Skeleton rechannelled = threeJoints();
  rechannelled.joints[1].channels = {Channel::Xrotation};
  EXPECT_FALSE(sameSkeleton(threeJoints(), rechannelled));
  Skeleton shorter = threeJoints();
  shorter.joints.pop_back();
  EXPECT_FALSE(sameSkeleton(threeJoints(), shorter));
}

}  // namespace
}  // namespace chaoreo
