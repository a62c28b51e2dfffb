#include "core/search/search_result.h"
#include "core/search/search_settings.h"

namespace chaoreo {

std::string_view searchStrategyName(SearchStrategy strategy) {
  switch (strategy) {
    case SearchStrategy::Greedy:
      return "greedy";
    case SearchStrategy::AStar:
      return "astar";
    case SearchStrategy::WeightedAStar:
      return "wastar";
  }
  return "?";
}

std::optional<SearchStrategy> parseSearchStrategy(std::string_view name) {
  for (SearchStrategy s :
       {SearchStrategy::Greedy, SearchStrategy::AStar, SearchStrategy::WeightedAStar}) {
    if (name == searchStrategyName(s)) return s;
  }
  return std::nullopt;
}

std::string_view searchStopName(SearchStop stop) {
  switch (stop) {
    case SearchStop::ReachedGoal:
      return "reached_goal";
    case SearchStop::Unreachable:
      return "unreachable";
    case SearchStop::FrontierExhausted:
      return "frontier_exhausted";
    case SearchStop::NodeBound:
      return "node_bound";
    case SearchStop::ExpansionBudget:
      return "expansion_budget";
    case SearchStop::TimeBudget:
      return "time_budget";
    case SearchStop::Cancelled:
      return "cancelled";
  }
  return "?";
}

}  // namespace chaoreo
