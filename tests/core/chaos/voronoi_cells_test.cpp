#include "core/chaos/voronoi_cells.h"

#include <gtest/gtest.h>

#include <random>

#include "core/chaos/projection.h"
#include "core/chaos/trajectory.h"

namespace chaoreo {
namespace {

double totalArea(const VoronoiCells& v) {
  double sum = 0.0;
  for (const auto& cell : v.cells) sum += signedArea(cell);
  return sum;
}

void expectPartition(const std::vector<Eigen::Vector2d>& points, const VoronoiCells& v) {
  ASSERT_EQ(v.cells.size(), points.size());
  EXPECT_NEAR(totalArea(v), v.box.area(), 1e-9 * v.box.area());
  const double tolerance = 1e-9 * (v.box.max - v.box.min).maxCoeff();
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_GT(signedArea(v.cells[i]), 0.0) << "cell " << i;
    EXPECT_TRUE(convexPolygonContains(v.cells[i], points[i], tolerance)) << "point " << i;
  }
}

TEST(VoronoiCells, RosslerReferencePointsTileTheBox) {
  const ChaoticSystem system = rosslerBradleyStuart();
  const auto start = advance(system, {1, 1, 1}, 0.01, 5000);
  const auto points = project(sampleTrajectory(system, start, {}, 2000), Projection::XY);
  const Box2 box = paddedBounds(points);
  expectPartition(points, buildVoronoiCells(points, box));
}

TEST(VoronoiCells, EachCellHoldsThePlaneNearestToItsPoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 300; ++i) points.emplace_back(u(rng), u(rng));
  const Box2 box{{-0.1, -0.1}, {1.1, 1.1}};
  const VoronoiCells v = buildVoronoiCells(points, box);
  expectPartition(points, v);
  std::uniform_real_distribution<double> inBox(-0.1, 1.1);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d q(inBox(rng), inBox(rng));
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < points.size(); ++i) {
      if ((points[i] - q).squaredNorm() < (points[nearest] - q).squaredNorm()) nearest = i;
    }
    EXPECT_TRUE(convexPolygonContains(v.cells[nearest], q, 1e-12)) << q.transpose();
  }
}

TEST(VoronoiCells, DegenerateInputs) {
  const Box2 box{{0, 0}, {4, 2}};
  // One point: the whole box.
  const VoronoiCells one = buildVoronoiCells({{1, 1}}, box);
  EXPECT_NEAR(signedArea(one.cells[0]), 8.0, 1e-12);
  // Collinear points: strips between bisectors.
  const std::vector<Eigen::Vector2d> line = {{0.5, 1}, {1.5, 1}, {3.5, 1}};
  const VoronoiCells strips = buildVoronoiCells(line, box);
  expectPartition(line, strips);
  EXPECT_NEAR(signedArea(strips.cells[0]), 2.0, 1e-12);
  EXPECT_NEAR(signedArea(strips.cells[2]), 2.0 * 1.5, 1e-12);
  // A repeated point: one of the two owns the cell, the other's is empty; still a tiling.
  const VoronoiCells repeated = buildVoronoiCells({{1, 1}, {3, 1}, {1, 1}}, box);
  EXPECT_NEAR(totalArea(repeated), 8.0, 1e-12);
  EXPECT_TRUE(repeated.cells[0].empty() != repeated.cells[2].empty());
  // Points outside the box still clip correctly; no points give no cells.
  const VoronoiCells outside = buildVoronoiCells({{-5, 1}, {2, 1}}, box);
  EXPECT_NEAR(totalArea(outside), 8.0, 1e-12);
  EXPECT_TRUE(outside.cells[0].empty());
  EXPECT_TRUE(buildVoronoiCells({}, box).cells.empty());
  EXPECT_THROW(buildVoronoiCells({{0, 0}}, Box2{{0, 0}, {0, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
