#pragma once
// The in-betweening search (the seed's section 2.3, docs/search.md): from a start body state
// to a goal body state through a trained grammar, one joint-graph edge per joint per frame.
// Best-first over body states with f = h (greedy), g + h (A*) or g + w h (weighted A*);
// successors from SuccessorBeam; at most settings.maxNodes nodes held (BoundedNodeStore,
// SMA*-style forgetting); stops on the goal, an exhausted frontier, the expansion or time
// budget, or cancellation, and always returns a path (the best partial one when it failed).

#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/search/search_result.h"
#include "core/search/search_settings.h"
#include "core/util/progress.h"

namespace chaoreo {

struct BodyStateSearch {
  const GrammarModel* model = nullptr;
  std::vector<int> start{};  // one state per skeleton joint (GrammarModel::snapPosture)
  std::vector<int> goal{};
  SearchSettings settings{};
  Progress progress{};  // cancellation is polled every few expansions; never throws Cancelled

  // Throws std::invalid_argument for a missing model, body states of the wrong size or with
  // states outside the vocabularies, weight < 1, beamWidth < 1 or maxNodes < 2. Everything that
  // happens during the search is reported in the result instead.
  SearchResult run() const;
};

}  // namespace chaoreo
