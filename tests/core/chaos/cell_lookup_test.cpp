#include "core/chaos/cell_lookup.h"

#include <gtest/gtest.h>

#include <random>

namespace chaoreo {
namespace {

std::vector<Eigen::Vector3d> randomPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  return points;
}

int bruteNearest(const std::vector<Eigen::Vector3d>& ref, const Eigen::Vector3d& q, bool planar) {
  int best = 0;
  double bestD = 1e300;
  for (int i = 0; i < static_cast<int>(ref.size()); ++i) {
    const Eigen::Vector3d d = ref[i] - q;
    const double dist = planar ? d.head<2>().squaredNorm() : d.squaredNorm();
    if (dist < bestD) {
      bestD = dist;
      best = i;
    }
  }
  return best;
}

TEST(CellLookup, Nearest3dAgreesWithBruteForce) {
  const auto ref = randomPoints(500, 1);
  const CellLocator locator(ref, CellMapping::Nearest3d);
  for (const auto& q : randomPoints(300, 2))
    EXPECT_EQ(locator.cellOf(q), bruteNearest(ref, q, false));
}

TEST(CellLookup, Nearest2dUsesOnlyTheProjection) {
  const auto ref = randomPoints(500, 3);
  const CellLocator locator(ref, CellMapping::Nearest2d, Projection::XY);
  for (auto q : randomPoints(300, 4)) {
    EXPECT_EQ(locator.cellOf(q), bruteNearest(ref, q, true));
    q.z() += 100.0;  // off the plane: same cell
    EXPECT_EQ(locator.cellOf(q), bruteNearest(ref, q, true));
  }
}

TEST(CellLookup, EveryReferencePointIsInItsOwnCell) {
  const auto ref = randomPoints(200, 5);
  for (CellMapping m : {CellMapping::Nearest3d, CellMapping::Nearest2d, CellMapping::Dabby}) {
    const CellLocator locator(ref, m, Projection::YZ);
    const auto cells = locator.cellsOf(ref);
    for (int i = 0; i < 200; ++i) EXPECT_EQ(cells[i], i) << cellMappingName(m);
  }
}

// cellsOf answers through a grid and a hint (the previous cell + 1); it must give cellOf's
// answers, the k-d tree's, also where two reference points are equally near (duplicates,
// as a trajectory that has settled on a fixed point has).
TEST(CellLookup, CellsOfGivesCellOfAnswersTiesIncluded) {
  auto ref = randomPoints(3000, 11);
  for (int i = 0; i < 200; ++i) ref.push_back(ref[static_cast<std::size_t>(i * 7)]);
  std::vector<Eigen::Vector3d> samples = randomPoints(500, 12);
  for (int i = 0; i < 300; ++i) {
    samples.push_back(ref[static_cast<std::size_t>(i * 7)]);  // exactly on a duplicate
    samples.push_back(ref[static_cast<std::size_t>(i)] + Eigen::Vector3d(1e-4, -2e-4, 0));
  }
  for (CellMapping m : {CellMapping::Nearest3d, CellMapping::Nearest2d}) {
    const CellLocator locator(ref, m, Projection::XZ);
    const auto cells = locator.cellsOf(samples);
    ASSERT_EQ(cells.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      EXPECT_EQ(cells[i], locator.cellOf(samples[i])) << cellMappingName(m) << " sample " << i;
    }
  }
}

TEST(CellLookup, DabbyTakesTheSmallestReferenceXAtOrAbove) {
  const std::vector<Eigen::Vector3d> ref = {{3, 0, 0}, {1, 9, 9}, {2, -9, 4}, {5, 0, 0}};
  const CellLocator locator(ref, CellMapping::Dabby);
  EXPECT_EQ(locator.cellOf({0.0, 0, 0}), 1);    // below all: smallest x
  EXPECT_EQ(locator.cellOf({1.5, 100, 0}), 2);  // y, z ignored
  EXPECT_EQ(locator.cellOf({2.0, 0, 0}), 2);    // equal counts as >=
  EXPECT_EQ(locator.cellOf({3.1, 0, 0}), 3);
  EXPECT_EQ(locator.cellOf({7.0, 0, 0}), 3);  // above all: the largest
}

TEST(CellLookup, NamesRoundTripAndEmptyReferenceThrows) {
  for (CellMapping m : {CellMapping::Nearest3d, CellMapping::Nearest2d, CellMapping::Dabby}) {
    EXPECT_EQ(cellMappingFromName(cellMappingName(m)), m);
  }
  EXPECT_FALSE(cellMappingFromName("voronoi"));
  EXPECT_THROW(CellLocator({}, CellMapping::Nearest3d), std::invalid_argument);
}

}  // namespace
}  // namespace chaoreo
