#include "core/motion/forward_kinematics.h"

#include <gtest/gtest.h>

#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"

namespace chaoreo {
namespace {

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-9) << "got " << a.transpose() << " expected " << b.transpose();
}

// Root ZXY with 6 channels, child XYZ (mixed orders), end site.
constexpr const char* kTwoJoints = R"(HIERARCHY
ROOT root
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT child
  {
    OFFSET 0 10 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.1
0 0 0 0 0 0 0 0 0
1 2 3 90 0 0 90 0 0
)";

TEST(ForwardKinematics, RestFrame) {
  const Clip clip = clipFromBvh(parseBvh(kTwoJoints, "two.bvh"));
  const WorldPose pose = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 0));
  expectNear(pose.jointPositions[1], {0, 10, 0});
  expectNear(pose.endSitePositions[0], {0, 15, 0});
}

TEST(ForwardKinematics, HandComputedMixedOrders) {
  const Clip clip = clipFromBvh(parseBvh(kTwoJoints, "two.bvh"));
  const WorldPose pose = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 1));
  expectNear(pose.jointPositions[0], {1, 2, 3});
  // Root Z 90: (0,10,0) -> (-10,0,0).
  expectNear(pose.jointPositions[1], {-9, 2, 3});
  // Child X 90 maps (0,5,0) to (0,0,5); root Z 90 leaves it there.
  expectNear(pose.endSitePositions[0], {-9, 2, 8});
}

TEST(ForwardKinematics, RootRotationOrderMatters) {
  // Same angles, ZXY vs XZY at the root: the child lands in different places.
  std::string xzy = kTwoJoints;
  xzy.replace(xzy.find("Zrotation Xrotation Yrotation"), 29, "Xrotation Zrotation Yrotation");
  std::string zxyRow = "1 2 3 90 90 0 0 0 0";
  auto withRow = [&](std::string text) {
    text.replace(text.find("1 2 3 90 0 0 90 0 0"), 19, zxyRow);
    return clipFromBvh(parseBvh(text, "t.bvh"));
  };
  const Clip a = withRow(kTwoJoints);
  const Clip b = withRow(xzy);
  const auto pa = forwardKinematics(a.skeleton, a.motion.posture(a.skeleton, 1));
  const auto pb = forwardKinematics(b.skeleton, b.motion.posture(b.skeleton, 1));
  // ZXY: qz*qx (0,10,0): qx -> (0,0,10), qz -> (0,0,10).
  expectNear(pa.jointPositions[1], {1, 2, 13});
  // XZY: qx*qz (0,10,0): qz -> (-10,0,0), qx -> (-10,0,0).
  expectNear(pb.jointPositions[1], {-9, 2, 3});
}

// A 6-channel child joint whose position channels repeat its OFFSET (studio style).
constexpr const char* kSixChannelChild = R"(HIERARCHY
ROOT hips
{
  OFFSET 0 100 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT spine
  {
    OFFSET 0 20 0
    CHANNELS 6 Zposition Xposition Yposition Zrotation Yrotation Xrotation
    End Site
    {
      OFFSET 0 10 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 100 0 0 0 0 0 0 20 0 0 0
5 100 0 0 0 0 1 0 22 0 0 0
)";

TEST(ForwardKinematics, SixChannelJointReplaceConvention) {
  const BvhDocument doc = parseBvh(kSixChannelChild, "six.bvh");
  EXPECT_EQ(detectPositionConvention(doc).convention, PositionConvention::Replace);
  const Clip clip = clipFromBvh(doc);
  const auto pose = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 1));
  expectNear(pose.jointPositions[0], {5, 100, 0});
  // spine channels (Z, X, Y) = (1, 0, 22) replace OFFSET.
  expectNear(pose.jointPositions[1], {5, 122, 1});
}

TEST(ForwardKinematics, SixChannelJointAdditiveOverride) {
  const Clip clip = clipFromBvh(parseBvh(kSixChannelChild, "six.bvh"),
                                {.positionConvention = PositionConvention::Additive});
  const auto pose = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 1));
  expectNear(pose.jointPositions[0], {5, 200, 0});
  expectNear(pose.jointPositions[1], {5, 242, 1});
}

TEST(ForwardKinematics, AdditiveRootDeltasDetected) {
  // Root OFFSET holds the hip height, channels hold small deltas (the modern-dance clips).
  constexpr const char* kDeltas = R"(HIERARCHY
ROOT hips
{
  OFFSET 0 100 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  End Site
  {
    OFFSET 0 10 0
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 1 0 0 0 0
5 -1 0 0 0 0
)";
  const BvhDocument doc = parseBvh(kDeltas, "delta.bvh");
  EXPECT_EQ(detectPositionConvention(doc).convention, PositionConvention::Additive);
  const Clip clip = clipFromBvh(doc);
  const auto pose = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 1));
  expectNear(pose.jointPositions[0], {5, 99, 0});
  expectNear(pose.endSitePositions[0], {5, 109, 0});
}

// Position channels on one axis only: under "replace" the other axes are 0 (Blender's
// importer: location = channels - rest head), under "additive" they keep the OFFSET.
TEST(ForwardKinematics, PartialPositionChannels) {
  constexpr const char* kPartial = R"(HIERARCHY
ROOT hips
{
  OFFSET 1 2 3
  CHANNELS 4 Yposition Zrotation Yrotation Xrotation
  End Site
  {
    OFFSET 0 1 0
  }
}
MOTION
Frames: 1
Frame Time: 0.1
10 0 0 0
)";
  const BvhDocument doc = parseBvh(kPartial, "partial.bvh");
  const Clip replace = clipFromBvh(doc, {.positionConvention = PositionConvention::Replace});
  expectNear(forwardKinematics(replace.skeleton, replace.motion.posture(replace.skeleton, 0)).jointPositions[0],
             {0, 10, 0});
  const Clip additive = clipFromBvh(doc, {.positionConvention = PositionConvention::Additive});
  expectNear(forwardKinematics(additive.skeleton, additive.motion.posture(additive.skeleton, 0)).jointPositions[0],
             {1, 12, 3});
}

}  // namespace
}  // namespace chaoreo
