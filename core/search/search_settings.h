#pragma once
// What the in-betweening search may do and how it ranks body states (docs/search.md).

#include <optional>
#include <string_view>

namespace chaoreo {

enum class SearchStrategy {
  Greedy,           // f = h: what the seed tried; fast, known to wander
  AStar,            // f = g + h: least-cost path within the successor beam
  WeightedAStar,    // f = g + w h, w >= 1: at most w times the least cost, far fewer expansions
};
std::string_view searchStrategyName(SearchStrategy strategy);                // "greedy", ...
std::optional<SearchStrategy> parseSearchStrategy(std::string_view name);  // inverse

struct SearchSettings {
  SearchStrategy strategy = SearchStrategy::WeightedAStar;
  double weight = 2.0;  // w of weighted A*; ignored otherwise; must be >= 1

  // Successor pruning (SuccessorBeam): at most `beamWidth` successors per expansion, and a
  // child joint's next state is kept only when P(child = r | parent's next state) >=
  // minInfluence in the influence diagram (falling back to all of the child's moves when that
  // would leave none). 0 keeps every move the graphs allow.
  int beamWidth = 8;
  // Longest path the synchronised heuristic plans for (SynchronisedHeuristic); 0 uses the plain
  // sum of per-joint Dijkstra distances (GoalHeuristic) alone.
  int horizon = 240;
  // > 0: look for a path of exactly this many steps (in-between frames + 1 at the model's rate),
  // so the fill needs no time warping; when no such path exists for the joints' graphs the
  // search falls back to free length (SearchResult::exactLength says which).
  int exactSteps = 0;
  // Search the skeleton root's rotation too. Off by default: the root's rotation holds the
  // heading in the room, and its corpus graph rarely links the headings of two random frames
  // (docs/search.md); the fill then SLERPs the root across the gap.
  bool searchRoot = false;
  double minInfluence = 1e-9;
  // 1: a child's move to r is also allowed when r is one edge (observed or kinematic bridge) of
  // the child's graph away from a state the diagram allows, so the diagram keeps the body near
  // the coordination seen in the corpus without cutting every route the bridges open. 0: only
  // the states the diagram allows (strict).
  int influenceReach = 1;
  // > 0: when the search honouring the diagram has not reached the goal after this many
  // expansions (budget, node bound or exhausted frontier), it starts again without the
  // diagram's pruning (minInfluence 0) in what is left of the budgets, and says so
  // (SearchResult::relaxedInfluence). 0: never relax.
  long relaxInfluenceAfter = 1000;

  // Hard bounds. maxNodes bounds the nodes held in memory at any moment (open + closed); when it
  // is reached the worst leaf is forgotten SMA*-style (its f is backed up into its parent, which
  // is re-opened if all its children are forgotten). maxNodes must be >= 2.
  int maxNodes = 100000;
  long maxExpansions = 200000;
  double timeLimitMs = 2000.0;  // wall time; <= 0 means no limit
};

}  // namespace chaoreo
