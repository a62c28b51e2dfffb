#include "core/search/search_result.h"
#include "core/search/search_settings.h"
#include "core/util/enum_names.h"

namespace chaoreo {
namespace {

constexpr EnumName<SearchStrategy> kStrategyNames[] = {{SearchStrategy::Greedy, "greedy"},
                                                       {SearchStrategy::AStar, "astar"},
                                                       {SearchStrategy::WeightedAStar, "wastar"}};

constexpr EnumName<SearchStop> kStopNames[] = {
    {SearchStop::ReachedGoal, "reached_goal"},
    {SearchStop::Unreachable, "unreachable"},
    {SearchStop::FrontierExhausted, "frontier_exhausted"},
    {SearchStop::NodeBound, "node_bound"},
    {SearchStop::ExpansionBudget, "expansion_budget"},
    {SearchStop::TimeBudget, "time_budget"},
    {SearchStop::Cancelled, "cancelled"}};

}  // namespace

// Both fall back to "?": the names are only reported, never read back but for the strategy,
// whose "?" no flag accepts.
std::string_view searchStrategyName(SearchStrategy strategy) {
  return enumName(kStrategyNames, strategy, "?");
}

std::optional<SearchStrategy> parseSearchStrategy(std::string_view name) {
  return enumFromName(kStrategyNames, name);
}

std::string_view searchStopName(SearchStop stop) {
  return enumName(kStopNames, stop, "?");
}

}  // namespace chaoreo
