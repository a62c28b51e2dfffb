#include "core/inbetween/evaluation_window.h"

#include <gtest/gtest.h>

#include "tests/core/inbetween/test_skeletons.h"

namespace chaoreo {
namespace {

using testing::oneLeg;
using testing::rotationAbout;

Clip walkingClip(int frames) {
  Clip clip;
  clip.name = "walk";
  clip.skeleton = oneLeg();
  clip.motion = Motion(clip.skeleton, frames, 1.0 / 30.0);
  for (int f = 0; f < frames; ++f) {
    clip.motion.translations(0)[f] = Eigen::Vector3d(3.0 + 0.1 * f, 1.0, -2.0 + 0.05 * f);
    clip.motion.rotation(0, f) = rotationAbout(Eigen::Vector3d::UnitY(), 30.0 + f);
    clip.motion.rotation(1, f) = rotationAbout(Eigen::Vector3d::UnitX(), 10.0);
  }
  return clip;
}

TEST(EvaluationWindow, WindowsStartEveryStrideAndLeaveTheLastFrameOut) {
  const WindowSettings s{.length = 65, .stride = 40, .contextFrames = 10};
  EXPECT_EQ(extractWindows(walkingClip(65), s).size(), 0u);
  EXPECT_EQ(extractWindows(walkingClip(66), s).size(), 1u);
  EXPECT_EQ(extractWindows(walkingClip(105), s).size(), 1u);
  const auto windows = extractWindows(walkingClip(106), s);
  ASSERT_EQ(windows.size(), 2u);
  EXPECT_EQ(windows[1].firstFrame, 40);
  EXPECT_EQ(windows[1].motion.frameCount(), 65);
  EXPECT_EQ(windows[1].clipName, "walk");
}

TEST(EvaluationWindow, CentresTheRootAndFacesPlusXAtTheLastContextFrame) {
  const auto windows = extractWindows(walkingClip(120), {.length = 50, .stride = 20, .contextFrames = 10});
  ASSERT_FALSE(windows.empty());
  for (const auto& w : windows) {
    double meanX = 0.0;
    double meanZ = 0.0;
    for (const auto& t : w.motion.translations(0)) {
      meanX += t.x();
      meanZ += t.z();
      EXPECT_NEAR(t.y(), 1.0, 1e-12);  // height is kept
    }
    EXPECT_NEAR(meanX / 50.0, 0.0, 1e-9);
    EXPECT_NEAR(meanZ / 50.0, 0.0, 1e-9);
    const Eigen::Vector3d facing = w.motion.rotation(0, 9) * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(facing.normalized().x(), 1.0, 1e-9);
    // Local rotations below the root are untouched; the turn is one rotation about y.
    EXPECT_TRUE(w.motion.rotation(1, 9).isApprox(rotationAbout(Eigen::Vector3d::UnitX(), 10.0)));
    const Eigen::Quaterniond turn0 = w.motion.rotation(0, 0) * rotationAbout(Eigen::Vector3d::UnitY(), 30.0 + w.firstFrame).conjugate();
    const Eigen::Quaterniond turn9 = w.motion.rotation(0, 9) * rotationAbout(Eigen::Vector3d::UnitY(), 39.0 + w.firstFrame).conjugate();
    EXPECT_NEAR(turn0.angularDistance(turn9), 0.0, 1e-9);
  }
}

TEST(EvaluationWindow, RejectsBadSettings) {
  EXPECT_THROW(extractWindows(walkingClip(100), {.length = 0, .stride = 1, .contextFrames = 1}),
               std::invalid_argument);
  EXPECT_THROW(extractWindows(walkingClip(100), {.length = 10, .stride = 0, .contextFrames = 1}),
               std::invalid_argument);
  EXPECT_THROW(extractWindows(walkingClip(100), {.length = 10, .stride = 5, .contextFrames = 11}),
               std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
