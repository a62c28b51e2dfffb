#include "core/variation/variation.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <tuple>

namespace chaoreo {

std::optional<std::string> VariationSettings::validate() const {
  if (auto problem = integration.validate()) return problem;
  for (double p : system.parameters) {
    if (!std::isfinite(p)) return std::string("system parameters must be finite");
  }
  if (!initialCondition.allFinite()) return std::string("initial condition must be finite");
  if (!perturbation.allFinite()) return std::string("perturbation must be finite");
  if (length && *length < 1) return fmt::format("length {} must be >= 1", *length);
  if (!(scoring.jarringThreshold >= 0.0)) return std::string("jarring threshold must be >= 0");
  if (!(scoring.distance.rotationWeight >= 0.0)) return std::string("rotation weight must be >= 0");
  return std::nullopt;
}

Variation variationOrder(int postureCount, const VariationSettings& settings) {
  if (auto problem = settings.validate()) throw std::invalid_argument(*problem);
  if (postureCount < 1) throw std::invalid_argument("a variation needs at least one posture");
  const IntegrationSettings& integration = settings.integration;
  const Eigen::Vector3d settled = advance(settings.system, settings.initialCondition,
                                          integration.step, integration.transientSteps);
  Variation v;
  std::tie(v.reference, v.trajectory) =
      sampleTrajectoryPair(settings.system, settled, postureCount, settled + settings.perturbation,
                           settings.length.value_or(postureCount), integration);
  const CellLocator locator(v.reference, settings.mapping, settings.projection);
  v.order = locator.cellsOf(v.trajectory);
  return v;
}

Variation makeVariation(const Clip& clip, const VariationSettings& settings) {
  Variation v = variationOrder(clip.motion.frameCount(), settings);
  v.transitions = findAbruptTransitions(clip, v.order, settings.scoring);
  return v;
}

Clip playOrder(const Clip& source, const std::vector<int>& order, Placement placement) {
  const int frames = source.motion.frameCount();
  Clip out;
  out.name = source.name + "-variation";
  out.sourcePath = source.sourcePath;
  out.skeleton = source.skeleton;
  out.motion = Motion(source.skeleton, static_cast<int>(order.size()), source.motion.frameTime());
  for (int j = 0; j < source.skeleton.jointCount(); ++j) {
    const auto from = source.motion.rotations(j);
    auto to = out.motion.rotations(j);
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (order[i] < 0 || order[i] >= frames) {
        throw std::out_of_range(fmt::format("order[{}] = {} is not a frame of the source (0..{})",
                                            i, order[i], frames - 1));
      }
      to[i] = from[static_cast<std::size_t>(order[i])];
    }
    if (!source.motion.hasTranslation(j)) continue;
    const auto fromT = source.motion.translations(j);
    auto toT = out.motion.translations(j);
    for (std::size_t i = 0; i < order.size(); ++i)
      toT[i] = fromT[static_cast<std::size_t>(order[i])];
  }
  if (placement == Placement::Travel && out.skeleton.jointCount() > 0) {
    // The root (joint 0) carries floor position and facing; without a translation track only
    // the facing can be carried on (its position is the fixed OFFSET).
    const int root = 0;
    std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(frames),
                                           out.skeleton.joints[root].offset);
    if (source.motion.hasTranslation(root)) {
      const auto t = source.motion.translations(root);
      positions.assign(t.begin(), t.end());
    }
    const std::vector<FloorTransform> placed =
        runPlacements(source.motion.rotations(root), positions, order, placement);
    auto rotations = out.motion.rotations(root);
    for (std::size_t i = 0; i < order.size(); ++i) {
      // The first run (identity) is copied bit for bit.
      if (placed[i].yaw == 0.0 && placed[i].translation.isZero(0.0)) continue;
      Eigen::Vector3d position = positions[static_cast<std::size_t>(order[i])];
      placeRoot(placed[i], rotations[i], position);
      if (source.motion.hasTranslation(root)) out.motion.translations(root)[i] = position;
    }
  }
  out.motion.makeSignContinuous();
  return out;
}

std::vector<FrameSpan> consecutiveRuns(const std::vector<int>& order) {
  std::vector<FrameSpan> runs;
  const int n = static_cast<int>(order.size());
  int begin = 0;
  for (int i = 1; i <= n; ++i) {
    if (i == n || order[i] != order[i - 1] + 1) {
      runs.push_back({begin, i});
      begin = i;
    }
  }
  return runs;
}

}  // namespace chaoreo
