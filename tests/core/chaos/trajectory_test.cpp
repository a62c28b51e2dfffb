#include "core/chaos/trajectory.h"

#include <gtest/gtest.h>

#include <cstring>

namespace chaoreo {
namespace {

TEST(ChaoticSystem, DerivativesMatchTheEquations) {
  const Eigen::Vector3d s(1.0, 2.0, 3.0);
  // Rössler a = 0.2, b = 0.2, c = 5.7: (-y - z, x + a y, b + z (x - c)).
  const Eigen::Vector3d r = rosslerClassic().derivative(s);
  EXPECT_DOUBLE_EQ(r.x(), -5.0);
  EXPECT_DOUBLE_EQ(r.y(), 1.4);
  EXPECT_DOUBLE_EQ(r.z(), 0.2 + 3.0 * (1.0 - 5.7));
  // Lorenz 10, 28, 8/3: (s (y - x), x (r - z) - y, x y - q z).
  const Eigen::Vector3d l = lorenzClassic().derivative(s);
  EXPECT_DOUBLE_EQ(l.x(), 10.0);
  EXPECT_DOUBLE_EQ(l.y(), 23.0);
  EXPECT_DOUBLE_EQ(l.z(), 2.0 - 8.0);
}

TEST(ChaoticSystem, PresetsByName) {
  EXPECT_EQ(chaoticSystemPreset(ChaoticSystemKind::Rossler, "bradley-stuart")->parameters[0],
            0.398);
  EXPECT_EQ(chaoticSystemPreset(ChaoticSystemKind::Rossler, "classic")->parameters[2], 5.7);
  EXPECT_EQ(chaoticSystemPreset(ChaoticSystemKind::Lorenz, "classic")->parameters[1], 28.0);
  EXPECT_FALSE(chaoticSystemPreset(ChaoticSystemKind::Lorenz, "bradley-stuart"));
  EXPECT_EQ(defaultChaoticSystem(ChaoticSystemKind::Rossler).parameters[1], 2.0);
}

// RK4 is fourth order: halving the step divides the error over a fixed time by about 16.
TEST(Trajectory, Rk4ConvergesAtFourthOrder) {
  const ChaoticSystem system = rosslerClassic();
  const Eigen::Vector3d start(1.0, 1.0, 1.0);
  const Eigen::Vector3d exact = advance(system, start, 0.125 / 64, 64 * 16);  // t = 2
  const double coarse = (advance(system, start, 0.125, 16) - exact).norm();
  const double fine = (advance(system, start, 0.0625, 32) - exact).norm();
  EXPECT_GT(coarse / fine, 12.0);
  EXPECT_LT(coarse / fine, 20.0);
}

TEST(Trajectory, SamplesAreStrideStepsApartAndStayOnTheAttractor) {
  const ChaoticSystem system = rosslerBradleyStuart();
  const IntegrationSettings settings{.step = 0.01, .transientSteps = 0, .stride = 7};
  const Eigen::Vector3d start = advance(system, {1, 1, 1}, 0.01, 5000);
  const auto samples = sampleTrajectory(system, start, settings, 2000);
  ASSERT_EQ(samples.size(), 2000u);
  EXPECT_EQ(samples[0], start);
  EXPECT_EQ(samples[1], advance(system, start, 0.01, 7));
  for (const auto& p : samples) EXPECT_LT(p.norm(), 100.0);
}

TEST(Trajectory, SameInputsGiveTheSameBits) {
  const IntegrationSettings settings;
  const auto a = sampleTrajectory(lorenzClassic(), {1, 1, 1}, settings, 500);
  const auto b = sampleTrajectory(lorenzClassic(), {1, 1, 1}, settings, 500);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector3d)), 0);
}

TEST(Trajectory, RejectsBadSettings) {
  const ChaoticSystem system = rosslerClassic();
  EXPECT_THROW(sampleTrajectory(system, {1, 1, 1}, {.step = 0.0}, 10), std::invalid_argument);
  EXPECT_THROW(sampleTrajectory(system, {1, 1, 1}, {.step = -1.0}, 10), std::invalid_argument);
  EXPECT_THROW(sampleTrajectory(system, {1, 1, 1}, {.stride = 0}, 10), std::invalid_argument);
  EXPECT_THROW(sampleTrajectory(system, {1, 1, 1}, {.transientSteps = -1}, 10),
               std::invalid_argument);
  EXPECT_THROW(sampleTrajectory(system, {1, 1, 1}, {}, -1), std::invalid_argument);
  EXPECT_TRUE(sampleTrajectory(system, {1, 1, 1}, {}, 0).empty());
}

TEST(Trajectory, ReportsADivergingFlow) {
  // Rössler with c < 0 has no attractor: the flow escapes to infinity.
  const ChaoticSystem escaping{ChaoticSystemKind::Rossler, {0.2, 0.2, -5.0}};
  EXPECT_THROW(sampleTrajectory(escaping, {1, 1, 1}, {.step = 0.05, .stride = 100}, 1000),
               std::runtime_error);
}

}  // namespace
}  // namespace chaoreo
