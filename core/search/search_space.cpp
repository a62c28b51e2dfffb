#include "core/search/search_space.h"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

namespace chaoreo {

namespace {

bool isStaticJoint(const GrammarModel& model, int joint) {
  return model.stateCount(joint) == 1 && model.graph(joint).weight(0, 0) != kNoEdge;
}

void checkBodyState(const GrammarModel& model, std::span<const int> state, const char* what) {
  if (static_cast<int>(state.size()) != model.jointCount()) {
    throw std::invalid_argument(fmt::format("search {}: {} joint states for a skeleton of {} joints",
                                            what, state.size(), model.jointCount()));
  }
  for (int j : model.modelledJoints()) {
    if (state[j] < 0 || state[j] >= model.stateCount(j)) {
      throw std::invalid_argument(fmt::format("search {}: joint '{}' has state {}, outside 0..{}",
                                              what, model.skeleton().joints[j].name, state[j],
                                              model.stateCount(j) - 1));
    }
  }
}

}  // namespace

SearchSpace::SearchSpace(const GrammarModel& model, std::span<const int> start,
                         std::span<const int> goal, bool searchRoot)
    : model_(&model) {
  checkBodyState(model, start, "start");
  checkBodyState(model, goal, "goal");
  template_.assign(model.jointCount(), kUnmodelledState);
  std::vector<int> activeIndex(model.jointCount(), -1);
  for (int j : model.modelledJoints()) {
    if (model.stateCount(j) > std::numeric_limits<CompactState>::max()) {
      throw std::invalid_argument(fmt::format("search: joint '{}' has {} states, more than {}",
                                              model.skeleton().joints[j].name,
                                              model.stateCount(j),
                                              std::numeric_limits<CompactState>::max()));
    }
    if (isStaticJoint(model, j)) {
      template_[j] = 0;
      continue;
    }
    if (!searchRoot && model.skeleton().joints[j].parent < 0) continue;  // stays kUnmodelledState
    activeIndex[j] = static_cast<int>(active_.size());
    active_.push_back(j);
    graphs_.push_back(&model.graph(j));
    start_.push_back(static_cast<CompactState>(start[j]));
    goal_.push_back(static_cast<CompactState>(goal[j]));
  }
  for (int j : active_) {
    const int parent = model.influence().parentOf(j);
    // A parent left out of the search (the root when it is not searched) conditions nothing.
    const bool known = parent >= 0 && (activeIndex[parent] >= 0 || template_[parent] >= 0);
    parentJoint_.push_back(known ? parent : -1);
    parentActive_.push_back(known ? activeIndex[parent] : -1);
    parentFixedState_.push_back(known && activeIndex[parent] < 0 ? template_[parent] : -1);
  }
}

std::vector<int> SearchSpace::expand(std::span<const CompactState> compact) const {
  std::vector<int> body = template_;
  for (std::size_t a = 0; a < active_.size(); ++a) body[active_[a]] = compact[a];
  return body;
}

}  // namespace chaoreo
