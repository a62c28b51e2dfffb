#pragma once
// The part of a GrammarModel the search walks, in compact form. Only "active" joints enter a
// search state: modelled joints that can change state. A modelled joint with a one-state
// vocabulary and a self-loop (a static joint) always stays put and is left out, which makes
// states small (the modern-dance skeleton has 100 joints, most of them static).

#include <cstdint>
#include <span>
#include <vector>

#include "core/grammar/grammar_model.h"

namespace chaoreo {

using CompactState = std::uint16_t;

class SearchSpace {
 public:
  // Throws std::invalid_argument when `start` or `goal` does not have one entry per skeleton
  // joint, or a modelled joint's state is outside its vocabulary (the message names the joint),
  // or a vocabulary has more states than CompactState holds.
  // `searchRoot` false leaves the skeleton root's rotation out of the search (its state is
  // kUnmodelledState along the path, and the fill interpolates it): the root's rotation holds
  // the dancer's heading in the room, whose corpus graph is a few disconnected chains.
  SearchSpace(const GrammarModel& model, std::span<const int> start, std::span<const int> goal,
              bool searchRoot = true);

  const GrammarModel& model() const { return *model_; }
  int activeCount() const { return static_cast<int>(active_.size()); }
  // Skeleton joint of active index a; active joints follow the influence diagram's order.
  int joint(int a) const { return active_[a]; }
  const TransitionGraph& graph(int a) const { return *graphs_[a]; }
  // The influence-diagram parent of active joint a: its active index (< a), or -1 when the
  // parent is a static joint (then parentFixedState(a) is its state) or a is the diagram root.
  int parentActive(int a) const { return parentActive_[a]; }
  int parentJoint(int a) const { return parentJoint_[a]; }  // -1 for the diagram root
  int parentFixedState(int a) const { return parentFixedState_[a]; }

  std::span<const CompactState> start() const { return start_; }
  std::span<const CompactState> goal() const { return goal_; }
  // The full body state (one entry per skeleton joint) of a compact one.
  std::vector<int> expand(std::span<const CompactState> compact) const;

 private:
  const GrammarModel* model_;
  std::vector<int> active_;
  std::vector<const TransitionGraph*> graphs_;
  std::vector<int> parentActive_;
  std::vector<int> parentJoint_;
  std::vector<int> parentFixedState_;
  std::vector<int> template_;  // the body state with every static joint's state filled in
  std::vector<CompactState> start_;
  std::vector<CompactState> goal_;
};

}  // namespace chaoreo
