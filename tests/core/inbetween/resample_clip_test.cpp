#include "core/inbetween/resample_clip.h"

#include <gtest/gtest.h>

#include "tests/core/inbetween/test_skeletons.h"

namespace chaoreo {
namespace {

using testing::oneLeg;
using testing::rotationAbout;

Clip turning(int frames, double fps) {
  Clip clip;
  clip.name = "turn";
  clip.skeleton = oneLeg();
  clip.motion = Motion(clip.skeleton, frames, 1.0 / fps);
  for (int f = 0; f < frames; ++f) {
    clip.motion.rotation(2, f) = rotationAbout(Eigen::Vector3d::UnitX(), 10.0 * f);
    clip.motion.translations(0)[f] = Eigen::Vector3d(0.5 * f, 1, 0);
  }
  return clip;
}

TEST(ResampleClip, KeepsEveryFourthFrameFrom120To30Fps) {
  const Clip out = resampleClip(turning(9, 120.0), 30.0);
  ASSERT_EQ(out.motion.frameCount(), 3);
  EXPECT_NEAR(out.motion.frameTime(), 1.0 / 30.0, 1e-15);
  EXPECT_NEAR(out.motion.rotation(2, 1).angularDistance(rotationAbout(Eigen::Vector3d::UnitX(), 40.0)), 0.0, 1e-9);
  EXPECT_TRUE(out.motion.translations(0)[2].isApprox(Eigen::Vector3d(4.0, 1, 0)));
}

TEST(ResampleClip, InterpolatesBetweenSourceFrames) {
  // 60 fps to 25 fps: output frame 1 is at source frame 2.4.
  const Clip out = resampleClip(turning(11, 60.0), 25.0);
  ASSERT_EQ(out.motion.frameCount(), 5);  // floor(10 / 60 * 25) + 1
  EXPECT_NEAR(out.motion.rotation(2, 1).angularDistance(rotationAbout(Eigen::Vector3d::UnitX(), 24.0)), 0.0, 1e-9);
  EXPECT_NEAR(out.motion.translations(0)[1].x(), 1.2, 1e-9);
}

TEST(ResampleClip, AStatedFrameTimeOverridesTheFiles) {
  // A file that claims 120 fps but was captured at 60: resampling to 30 keeps every second frame.
  const Clip out = resampleClip(turning(9, 120.0), 30.0, 1.0 / 60.0);
  ASSERT_EQ(out.motion.frameCount(), 5);
  EXPECT_TRUE(out.motion.translations(0)[1].isApprox(Eigen::Vector3d(1.0, 1, 0)));
}

TEST(ResampleClip, RejectsABadRate) {
  EXPECT_THROW(resampleClip(turning(3, 30.0), 0.0), std::invalid_argument);
  Clip empty = turning(3, 30.0);
  empty.motion = Motion(empty.skeleton, 0, 1.0 / 30.0);
  EXPECT_THROW(resampleClip(empty, 30.0), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
