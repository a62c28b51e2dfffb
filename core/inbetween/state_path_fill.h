#pragma once
// From a searched path of body states back to motion (docs/search.md, "From states to motion"):
// the frames of a gap are filled by walking the path at a uniform pace, so a path of any length
// fits any number of frames (the path's own length is its natural duration at the model's rate).

#include <span>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/inbetween/gap.h"
#include "core/motion/motion.h"

namespace chaoreo {

enum class RootPath {
  Linear,   // LERP from the frame before the gap to the frame after (as the SLERP baseline)
  Hermite,  // cubic Hermite: matches the root velocity at both ends where neighbours exist
};

struct PathFillOptions {
  RootPath root = RootPath::Hermite;
  // Passes of a [1/4, 1/2, 1/4] filter over the path's interior key rotations: vocabulary
  // states are up to ~8 degrees off the corpus, and the filter takes that jitter out.
  int smoothingPasses = 1;
  // Pin ankles planted at both ends (pinPlantedFeet), tolerance as a fraction of the
  // skeleton's rest height. <= 0 turns pinning off.
  double plantTolerance = 0.03;
};

// Writes frames gap.before+1 .. gap.after-1 of `motion` (whose skeleton is the model's) from
// `path` (body states, first ~ the frame before the gap, last ~ the frame after).
// Modelled joints: state rotations (GrammarModel::stateRotation), each key offset so that the
// path starts exactly at frame `before` and ends exactly at frame `after`: the offset rotation
// blends by SLERP from (q_before * key_0^-1) to (q_after * key_last^-1) across the gap.
// Unmodelled joints, joints whose path state is kUnmodelledState (the root when the search left
// it out) and non-root translations: SLERP / LERP between the two frames. Every
// rotation is sign-aligned to the frame before it. Throws std::invalid_argument for an empty
// path, a body state of the wrong size, or a gap outside the motion.
void fillGapFromStatePath(const GrammarModel& model, std::span<const std::vector<int>> path,
                          Motion& motion, const Gap& gap, const PathFillOptions& options = {});

}  // namespace chaoreo
