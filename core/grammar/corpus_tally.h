#pragma once
// The counting pass of streamed training: every frame of every usable clip snapped to the
// learned vocabularies, and per joint the transitions between consecutive frames (nothing
// across clips) and the (parent state, child state) co-occurrences of the influence diagram
// counted. Clips are read on worker threads in any order, each worker into its own tallies,
// merged at the end: the counts are integers, so the result does not depend on the order.

#include <functional>
#include <vector>

#include "core/grammar/clip_source.h"
#include "core/grammar/influence_diagram.h"
#include "core/grammar/pair_counts.h"
#include "core/grammar/transition_graph.h"
#include "core/grammar/vocabulary.h"
#include "core/util/progress.h"

namespace chaoreo {

struct CorpusTally {
  std::vector<PairCounts> transitions;  // per skeleton joint, states x states
  std::vector<PairCounts> influence;    // per child joint, parent states x child states
};

struct CorpusTallyJob {
  const ClipSource* source = nullptr;
  std::vector<bool> usable;  // per clip: the ones the sample took
  // Per skeleton joint; empty for an unmodelled joint.
  const std::vector<Vocabulary>* vocabularies = nullptr;
  const InfluenceTopology* topology = nullptr;
  SelfLoopPolicy selfLoops = SelfLoopPolicy::Counted;
  int threads = 1;
  const Progress* progress = nullptr;  // check() per clip
  // After each clip, one call at a time: (clip index, its frames); a clip that could not be
  // read again (changed since the first pass) is reported with -1 frames and not counted.
  std::function<void(std::size_t, int, const std::string&)> onClip;

  CorpusTally run() const;
};

// The tallies as the graph and diagram builders take them (TransitionGraph::fromCounts,
// InfluenceDiagram::fromCounts); the order is that of fromSequences/fromStates.
std::vector<Transition> transitionCounts(const PairCounts& counts);
std::vector<InfluenceDiagram::CountEntry> influenceCounts(const PairCounts& counts);

}  // namespace chaoreo
