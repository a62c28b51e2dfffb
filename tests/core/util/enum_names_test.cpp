// The enum<->name tables: every value of each enum names itself and reads back; unknown names
// are refused; an out-of-range value gets the fallback its table documents.

#include "core/util/enum_names.h"

#include <gtest/gtest.h>

#include "core/chaos/cell_lookup.h"
#include "core/chaos/chaotic_system.h"
#include "core/chaos/projection.h"
#include "core/grammar/transition_graph.h"
#include "core/io/export_format.h"
#include "core/search/search_result.h"
#include "core/search/search_settings.h"

namespace chaoreo {
namespace {

enum class Colour { Red, Green };
constexpr EnumName<Colour> kColours[] = {{Colour::Red, "red"}, {Colour::Green, "green"}};

TEST(EnumNames, LooksUpBothWays) {
  EXPECT_EQ(enumName(kColours, Colour::Green, "?"), "green");
  EXPECT_EQ(enumFromName(kColours, "red"), Colour::Red);
  EXPECT_EQ(enumFromName(kColours, "Red"), std::nullopt);  // exact, case-sensitive
  EXPECT_EQ(enumFromName(kColours, ""), std::nullopt);
  EXPECT_EQ(enumName(kColours, static_cast<Colour>(7), "fallback"), "fallback");
}

TEST(EnumNames, EveryTableRoundTrips) {
  for (auto p : {Projection::XY, Projection::XZ, Projection::YZ})
    EXPECT_EQ(projectionFromName(projectionName(p)), p);
  for (auto m : {CellMapping::Nearest3d, CellMapping::Nearest2d, CellMapping::Dabby})
    EXPECT_EQ(cellMappingFromName(cellMappingName(m)), m);
  for (auto k : {ChaoticSystemKind::Rossler, ChaoticSystemKind::Lorenz})
    EXPECT_EQ(chaoticSystemFromName(chaoticSystemName(k)), k);
  for (auto s : {SelfLoopPolicy::Counted, SelfLoopPolicy::Collapsed, SelfLoopPolicy::Excluded})
    EXPECT_EQ(parseSelfLoopPolicy(selfLoopPolicyName(s)), s);
  for (auto s : {SearchStrategy::Greedy, SearchStrategy::AStar, SearchStrategy::WeightedAStar})
    EXPECT_EQ(parseSearchStrategy(searchStrategyName(s)), s);
  EXPECT_EQ(searchStopName(SearchStop::NodeBound), "node_bound");
  EXPECT_EQ(exportFormatName(ExportFormat::Glb), "glTF binary");
}

TEST(EnumNames, DocumentedFallbacks) {
  // Names that are read back fall back to the default value's name; shown-only ones to "?".
  EXPECT_EQ(projectionName(static_cast<Projection>(9)), "xy");
  EXPECT_EQ(cellMappingName(static_cast<CellMapping>(9)), "nearest3d");
  EXPECT_EQ(chaoticSystemName(static_cast<ChaoticSystemKind>(9)), "lorenz");
  EXPECT_EQ(selfLoopPolicyName(static_cast<SelfLoopPolicy>(9)), "counted");
  EXPECT_EQ(searchStrategyName(static_cast<SearchStrategy>(9)), "?");
  EXPECT_EQ(searchStopName(static_cast<SearchStop>(99)), "?");
  EXPECT_EQ(exportFormatName(static_cast<ExportFormat>(9)), "?");
}

}  // namespace
}  // namespace chaoreo
