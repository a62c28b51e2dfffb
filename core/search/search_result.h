#pragma once
// What the in-betweening search returns: the path (or the best part of one) and why it stopped.

#include <string>
#include <string_view>
#include <vector>

namespace chaoreo {

enum class SearchStop {
  ReachedGoal,
  Unreachable,        // some joint's goal state cannot be reached from its start state
  FrontierExhausted,  // every body state the successor rule allows was tried
  NodeBound,          // the memory bound is smaller than the path needs
  ExpansionBudget,
  TimeBudget,
  Cancelled,          // Progress::cancelRequested was set
};
std::string_view searchStopName(SearchStop stop);  // "reached_goal", "unreachable", ...

struct SearchResult {
  bool reachedGoal = false;
  SearchStop stop = SearchStop::FrontierExhausted;
  std::string reason;  // one sentence for people: why it stopped, naming the joint if one is to blame

  // Body states (one entry per skeleton joint, kUnmodelledState for unmodelled joints) from the
  // start to the goal, or, when the goal was not reached, to the state of least h seen.
  std::vector<std::vector<int>> path;
  double cost = 0.0;                  // g of the last path state: sum of edge weights
  double remainingHeuristic = 0.0;    // h of the last path state; 0 when the goal was reached
  double startHeuristic = 0.0;        // h of the start state
  bool exactLength = false;           // searched for SearchSettings::exactSteps steps exactly
  // The path was found with the influence pruning relaxed (SearchSettings::relaxInfluenceAfter).
  bool relaxedInfluence = false;

  long expansions = 0;
  long generated = 0;    // successors produced by the beam
  long forgotten = 0;    // nodes dropped to stay within maxNodes
  int peakNodes = 0;     // most nodes held at once (never above SearchSettings::maxNodes)
  double milliseconds = 0.0;

  // In-between frames at the model's own frame rate: path length - 2 (0 for paths of <= 2 states).
  int naturalFrames() const { return path.size() > 2 ? static_cast<int>(path.size()) - 2 : 0; }
};

}  // namespace chaoreo
