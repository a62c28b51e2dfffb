#include "app/cli/search_options.h"

namespace chaoreo::cli {

void SearchOptions::addTo(CLI::App& command, const std::string& budgetScope) {
  command.add_option("--strategy", strategy, "greedy|astar|wastar")
      ->check(CLI::IsMember({"greedy", "astar", "wastar"}))
      ->capture_default_str();
  command.add_option("--weight", settings.weight, "Weight of h in weighted A* (>= 1)")
      ->capture_default_str();
  command.add_option("--beam", settings.beamWidth, "Successors kept per expansion")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.add_option("--max-nodes", settings.maxNodes, "Most search nodes held in memory")
      ->capture_default_str();
  command.add_option("--max-expansions", settings.maxExpansions, "Expansion budget " + budgetScope)
      ->capture_default_str();
  command
      .add_option("--time-ms", settings.timeLimitMs,
                  "Wall-time budget " + budgetScope + " in ms (0 = none)")
      ->capture_default_str();
}

SearchSettings SearchOptions::resolved() const {
  SearchSettings out = settings;
  out.strategy = parseSearchStrategy(strategy).value_or(SearchStrategy::WeightedAStar);
  return out;
}

}  // namespace chaoreo::cli
