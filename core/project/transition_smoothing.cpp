#include "core/project/transition_smoothing.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/inbetween/gap.h"
#include "core/inbetween/state_path_fill.h"
#include "core/search/body_state_search.h"

namespace chaoreo {

TransitionSmoothingResult TransitionSmoothingJob::run() const {
  if (!model || !played) throw std::invalid_argument("smoothing needs a model and a clip");
  const Skeleton& skeleton = played->skeleton;
  if (model->jointCount() != skeleton.jointCount()) {
    throw std::invalid_argument(fmt::format("the model has {} joints, the clip {}",
                                            model->jointCount(), skeleton.jointCount()));
  }
  const int frames = played->motion.frameCount();
  Gap gap;
  gap.before = std::max(0, transitionIndex - halfWindow - 1);
  gap.after = std::min(frames - 1, transitionIndex + halfWindow);
  if (transitionIndex < 1 || transitionIndex >= frames || gap.length() < 1) {
    throw std::invalid_argument(
        fmt::format("transition at frame {} leaves no frames to fill", transitionIndex));
  }
  progress.check();
  BodyStateSearch bodySearch;
  bodySearch.model = model;
  bodySearch.start = model->snapPosture(played->motion.posture(skeleton, gap.before));
  bodySearch.goal = model->snapPosture(played->motion.posture(skeleton, gap.after));
  bodySearch.settings = search;
  bodySearch.progress = progress;
  SearchResult result = bodySearch.run();
  progress.check();
  if (result.path.empty())
    throw std::runtime_error("the search returned no path: " + result.reason);

  Motion motion = played->motion;
  fillGapFromStatePath(*model, result.path, motion, gap);
  ProjectFill fill;
  fill.transitionIndex = transitionIndex;
  fill.begin = gap.before + 1;
  fill.end = gap.after;
  for (int f = fill.begin; f < fill.end; ++f) {
    Posture posture = motion.posture(skeleton, f);
    fill.rotations.push_back(std::move(posture.rotations));
    fill.translations.push_back(std::move(posture.translations));
  }
  fill.reachedGoal = result.reachedGoal;
  fill.cost = result.cost;
  fill.expansions = result.expansions;
  fill.milliseconds = result.milliseconds;
  return {std::move(fill), std::move(result)};
}

}  // namespace chaoreo
