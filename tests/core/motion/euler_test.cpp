#include "core/motion/euler.h"

#include <gtest/gtest.h>

#include <random>

namespace chaoreo {
namespace {

TEST(Euler, SingleAxisMatchesAngleAxis) {
  const Eigen::Quaterniond q = axisRotation(2, 90.0);
  const Eigen::Vector3d v = q * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), 1.0, 1e-12);
}

TEST(Euler, ComposesInChannelOrder) {
  // Channels "Xrotation Zrotation": q = qx * qz, so Z acts on the vector first.
  const int xz[] = {0, 2};
  const double angles[] = {90.0, 90.0};
  const Eigen::Vector3d v = eulerToQuaternion(xz, angles) * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(v.x(), -1.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
}

TEST(Euler, DecompositionRoundTripsEveryOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-179.0, 179.0);
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& order : orders) {
    for (int i = 0; i < 200; ++i) {
      const double a[3] = {angle(rng), angle(rng) * 0.49, angle(rng)};
      const Eigen::Quaterniond q = eulerToQuaternion(order, a);
      const auto e = quaternionToEuler(q, std::span<const int, 3>(order), {a[0], a[1], a[2]});
      EXPECT_NEAR(std::abs(eulerToQuaternion(order, e).dot(q)), 1.0, 1e-10);
      // Near the original angles the decomposition returns the original angles.
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], a[k], 1e-6);
    }
  }
}

TEST(Euler, ContinuityAcrossTheWrap) {
  const int zyx[] = {2, 1, 0};
  const double a[] = {179.0, 10.0, 5.0};
  const double b[] = {-179.0, 10.0, 5.0};  // two degrees further, written wrapped
  const auto e = quaternionToEuler(eulerToQuaternion(zyx, b), std::span<const int, 3>(zyx), {a[0], a[1], a[2]});
  EXPECT_NEAR(e[0], 181.0, 1e-6);
}

}  // namespace
}  // namespace chaoreo
