#include "core/chaos/point_grid.h"

#include <gtest/gtest.h>

#include <random>

namespace chaoreo {
namespace {

template <int Dim>
std::vector<Eigen::Matrix<double, Dim, 1>> randomPoints(int n, unsigned seed, double scale = 10.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Eigen::Matrix<double, Dim, 1>> points(static_cast<std::size_t>(n));
  for (auto& p : points) {
    for (int d = 0; d < Dim; ++d) p[d] = u(rng);
  }
  return points;
}

// The nearest point and whether another is exactly as near.
template <int Dim>
std::pair<int, bool> bruteNearest(const std::vector<Eigen::Matrix<double, Dim, 1>>& points,
                                  const Eigen::Matrix<double, Dim, 1>& q) {
  int best = -1;
  double bestDistance = 1e300;
  bool tie = false;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const double d = (points[i] - q).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = i;
      tie = false;
    } else if (d == bestDistance) {
      tie = true;
    }
  }
  return {best, tie};
}

// Every answer is the nearest point; near the points, with the answer as hint (the case
// the grid is for), it always answers.
template <int Dim>
void expectAgreesWithBruteForce(const std::vector<Eigen::Matrix<double, Dim, 1>>& points,
                                unsigned seed) {
  using Point = Eigen::Matrix<double, Dim, 1>;
  const PointGrid<Dim> grid(points);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> anyPoint(0, static_cast<int>(points.size()) - 1);
  for (const Point& q : randomPoints<Dim>(400, seed + 1, 12.0)) {
    const auto [nearest, tie] = bruteNearest(points, q);
    for (const int hint : {nearest, anyPoint(rng)}) {
      if (const auto found = grid.uniqueNearest(q, hint)) {
        EXPECT_FALSE(tie);
        EXPECT_EQ(*found, nearest);
      }
    }
  }
  const auto offsets = randomPoints<Dim>(400, seed + 2, 1e-3);
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const Point q = points[k * 2] + offsets[k];
    const auto [nearest, tie] = bruteNearest(points, q);
    ASSERT_FALSE(tie);
    EXPECT_EQ(grid.uniqueNearest(q, nearest), nearest);
    if (const auto found = grid.uniqueNearest(q, anyPoint(rng))) {
      EXPECT_EQ(*found, nearest);
    }
  }
}

TEST(PointGrid, Nearest3dAgreesWithBruteForce) {
  expectAgreesWithBruteForce<3>(randomPoints<3>(2000, 1), 2);
}

TEST(PointGrid, Nearest2dAgreesWithBruteForce) {
  expectAgreesWithBruteForce<2>(randomPoints<2>(2000, 3), 4);
}

TEST(PointGrid, ThinAndFlatBoxesStayCorrect) {
  // Points along a line in 3D, and in a plane: extents of very different sizes.
  auto line = randomPoints<3>(1000, 5);
  for (auto& p : line) p = Eigen::Vector3d(p.x(), 1e-12 * p.y(), 2.0);
  expectAgreesWithBruteForce<3>(line, 6);
  auto flat = randomPoints<3>(1000, 7);
  for (auto& p : flat) p.z() = 0.5;
  expectAgreesWithBruteForce<3>(flat, 8);
}

TEST(PointGrid, TiesAreLeftToTheCaller) {
  // Two copies of one point: either is nearest, so the grid does not choose.
  std::vector<Eigen::Vector3d> points = randomPoints<3>(100, 9);
  points.push_back(points[10]);
  const PointGrid<3> grid(points);
  const Eigen::Vector3d q = points[10] + Eigen::Vector3d(1e-3, 0, 0);
  EXPECT_FALSE(grid.uniqueNearest(q, 10));
  EXPECT_FALSE(grid.uniqueNearest(q, 100));
  EXPECT_FALSE(grid.uniqueNearest(q, 0));
}

TEST(PointGrid, OnePointAndAllPointsEqual) {
  const std::vector<Eigen::Vector3d> one = {Eigen::Vector3d(1, 2, 3)};
  EXPECT_EQ(PointGrid<3>(one).uniqueNearest(Eigen::Vector3d(50, -4, 0), 0), 0);
  const std::vector<Eigen::Vector3d> same(5, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(PointGrid<3>(same).uniqueNearest(Eigen::Vector3d(0, 0, 0), 2));
}

}  // namespace
}  // namespace chaoreo
