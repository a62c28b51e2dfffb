#include "core/inbetween/baseline_fill.h"

#include <gtest/gtest.h>

#include <numbers>

namespace chaoreo {
namespace {

Skeleton rootOnly() {
  Skeleton s;
  Joint root;
  root.name = "root";
  root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
  s.joints.push_back(root);
  return s;
}

Eigen::Quaterniond aboutZ(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
}

Motion fiveFrames() {
  const Skeleton s = rootOnly();
  Motion m(s, 5, 1.0 / 30.0);
  for (int f = 0; f < 5; ++f) {
    m.rotation(0, f) = aboutZ(1000);  // garbage inside the gap, overwritten by the fills
    m.translations(0)[f] = Eigen::Vector3d(100, 100, 100);
  }
  m.rotation(0, 0) = aboutZ(0);
  m.translations(0)[0] = Eigen::Vector3d(0, 1, 0);
  m.rotation(0, 4) = aboutZ(80);
  m.translations(0)[4] = Eigen::Vector3d(4, 1, -8);
  return m;
}

TEST(BaselineFill, ZeroVelocityRepeatsTheLastContextFrame) {
  Motion m = fiveFrames();
  fillZeroVelocity(m, {.before = 0, .after = 4});
  for (int f = 1; f < 4; ++f) {
    EXPECT_TRUE(m.rotation(0, f).isApprox(aboutZ(0)));
    EXPECT_TRUE(m.translations(0)[f].isApprox(Eigen::Vector3d(0, 1, 0)));
  }
  EXPECT_TRUE(m.rotation(0, 4).isApprox(aboutZ(80)));  // the target is untouched
}

TEST(BaselineFill, InterpolationIsLerpAndSlerpWithInteriorWeights) {
  Motion m = fiveFrames();
  fillInterpolation(m, {.before = 0, .after = 4});
  for (int f = 1; f < 4; ++f) {
    EXPECT_NEAR(m.rotation(0, f).angularDistance(aboutZ(20.0 * f)), 0.0, 1e-9) << f;
    EXPECT_TRUE(m.translations(0)[f].isApprox(Eigen::Vector3d(f, 1, -2.0 * f))) << f;
  }
}

TEST(BaselineFill, InterpolationTakesTheShortArcWhateverTheSign) {
  Motion m = fiveFrames();
  m.rotation(0, 4).coeffs() = -aboutZ(80).coeffs();
  fillInterpolation(m, {.before = 0, .after = 4});
  EXPECT_NEAR(m.rotation(0, 2).angularDistance(aboutZ(40)), 0.0, 1e-9);
}

TEST(BaselineFill, RejectsAGapOutsideTheMotion) {
  Motion m = fiveFrames();
  EXPECT_THROW(fillInterpolation(m, {.before = 2, .after = 5}), std::invalid_argument);
  EXPECT_THROW(fillZeroVelocity(m, {.before = -1, .after = 3}), std::invalid_argument);
  EXPECT_THROW(fillInterpolation(m, {.before = 3, .after = 3}), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
