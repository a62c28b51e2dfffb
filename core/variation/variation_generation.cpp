#include "core/variation/variation_generation.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/chaos/cell_lookup.h"
#include "core/chaos/chaotic_system.h"
#include "core/chaos/projection.h"

namespace chaoreo {

VariationSettings toVariationSettings(const VariationParameters& p) {
  VariationSettings s;
  const auto kind = chaoticSystemFromName(p.system);
  if (!kind) throw std::invalid_argument(fmt::format("unknown system \"{}\"", p.system));
  s.system.kind = *kind;
  s.system.parameters = p.systemParameters;
  s.initialCondition = p.initialCondition;
  s.perturbation = p.perturbation;
  s.integration.step = p.step;
  s.integration.transientSteps = p.transientSteps;
  s.integration.stride = p.stride;
  const auto mapping = cellMappingFromName(p.mapping);
  if (!mapping) throw std::invalid_argument(fmt::format("unknown mapping \"{}\"", p.mapping));
  s.mapping = *mapping;
  const auto projection = projectionFromName(p.projection);
  if (!projection) {
    throw std::invalid_argument(fmt::format("unknown projection \"{}\"", p.projection));
  }
  s.projection = *projection;
  s.length = p.length;
  s.scoring.distance.rotationWeight = p.rotationWeight;
  s.scoring.jarringThreshold = p.jarringThreshold;
  const auto placement = placementFromName(p.placement);
  if (!placement) {
    throw std::invalid_argument(
        fmt::format("unknown placement \"{}\" (travel or absolute)", p.placement));
  }
  s.placement = *placement;
  if (auto problem = s.validate()) throw std::invalid_argument(*problem);
  return s;
}

VariationParameters toVariationParameters(const VariationSettings& s) {
  VariationParameters p;
  p.system = std::string(chaoticSystemName(s.system.kind));
  p.systemParameters = s.system.parameters;
  p.initialCondition = s.initialCondition;
  p.perturbation = s.perturbation;
  p.step = s.integration.step;
  p.transientSteps = s.integration.transientSteps;
  p.stride = s.integration.stride;
  p.mapping = std::string(cellMappingName(s.mapping));
  p.projection = std::string(projectionName(s.projection));
  p.length = s.length;
  p.rotationWeight = s.scoring.distance.rotationWeight;
  p.jarringThreshold = s.scoring.jarringThreshold;
  p.placement = std::string(placementName(s.placement));
  return p;
}

GeneratedVariation generateVariation(const Clip& source, int sourceClip,
                                     const VariationParameters& parameters, std::string name) {
  const Variation made = makeVariation(source, toVariationSettings(parameters));
  GeneratedVariation out;
  out.variation.name = std::move(name);
  out.variation.sourceClip = sourceClip;
  out.variation.parameters = parameters;
  out.variation.order = made.order;
  for (const AbruptTransition& t : made.transitions) {
    out.variation.transitions.push_back({t.index, t.from, t.to, t.difference.score, t.jarring});
  }
  out.reference = made.reference;
  out.trajectory = made.trajectory;
  return out;
}

Clip playVariation(const Clip& source, const ProjectVariation& variation) {
  return spliceFills(
      playOrder(source, variation.order, toVariationSettings(variation.parameters).placement),
      variation.fills);
}

Clip spliceFills(const Clip& ordered, const std::vector<ProjectFill>& fills) {
  if (fills.empty()) return ordered;
  const Skeleton& skeleton = ordered.skeleton;
  const int orderFrames = ordered.motion.frameCount();
  int frames = orderFrames;
  for (const ProjectFill& fill : fills) frames += fill.frameCount() - (fill.end - fill.begin);
  Clip played = ordered;
  played.motion = Motion(skeleton, frames, ordered.motion.frameTime());
  const bool rootMoves = skeleton.jointCount() > 0 && ordered.motion.hasTranslation(0);
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // sum of the shifts of the fills so far
  const auto copy = [&](int out, int frame) {
    Posture posture = ordered.motion.posture(skeleton, frame);
    if (rootMoves) posture.translations[0] += shift;
    played.motion.setPosture(out, posture);
  };
  int out = 0;
  int next = 0;  // next output frame of the unfilled order
  for (const ProjectFill& fill : fills) {
    for (; next < fill.begin; ++next) copy(out++, next);
    for (int f = 0; f < fill.frameCount(); ++f) {
      if (static_cast<int>(fill.rotations[f].size()) != skeleton.jointCount()) {
        throw std::invalid_argument(fmt::format("fill at frame {} has {} joints, the clip {}",
                                                fill.begin, fill.rotations[f].size(),
                                                skeleton.jointCount()));
      }
      played.motion.setPosture(out++, Posture{fill.rotations[f], fill.translations[f]});
    }
    next = std::max(next, fill.end);
    shift += fill.shift;
  }
  for (; next < orderFrames; ++next) copy(out++, next);
  played.motion.makeSignContinuous();
  return played;
}

int playedFrameOf(const ProjectVariation& variation, int frame) {
  int shift = 0;
  for (const ProjectFill& fill : variation.fills) {
    if (frame < fill.begin) break;
    if (frame < fill.end) return fill.begin + shift;
    shift += fill.frameCount() - (fill.end - fill.begin);
  }
  return frame + shift;
}

bool overlapsFill(const ProjectVariation& variation, int begin, int end) {
  // An insert fill (begin == end) occupies its seam's frame, and so does an empty query: a
  // seam smoothed by insertion is smoothed.
  end = std::max(end, begin + 1);
  return std::any_of(variation.fills.begin(), variation.fills.end(), [&](const ProjectFill& f) {
    return begin < std::max(f.end, f.begin + 1) && f.begin < end;
  });
}

int insertFill(ProjectVariation& variation, ProjectFill fill) {
  if (overlapsFill(variation, fill.begin, fill.end)) {
    throw std::invalid_argument(
        fmt::format("frames [{}, {}) overlap an accepted fill", fill.begin, fill.end));
  }
  auto at = std::find_if(variation.fills.begin(), variation.fills.end(),
                         [&](const ProjectFill& f) { return f.begin > fill.begin; });
  const int position = static_cast<int>(at - variation.fills.begin());
  variation.fills.insert(at, std::move(fill));
  return position;
}

}  // namespace chaoreo
