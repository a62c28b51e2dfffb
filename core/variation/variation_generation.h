#pragma once
// Between the project's plain variation parameters and the chaos module: converting them to
// VariationSettings, generating a variation of a clip into project form, and playing a
// project variation (its order with its accepted fills spliced in) as a clip.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/motion/motion.h"
#include "core/project/project.h"
#include "core/variation/variation.h"

namespace chaoreo {

// Throws std::invalid_argument naming an unknown system, mapping or projection, or the first
// bad field VariationSettings::validate() reports.
VariationSettings toVariationSettings(const VariationParameters& parameters);
VariationParameters toVariationParameters(const VariationSettings& settings);

struct GeneratedVariation {
  ProjectVariation variation;
  std::vector<Eigen::Vector3d> reference;   // one point per source frame
  std::vector<Eigen::Vector3d> trajectory;  // one point per output frame
};

// makeVariation on `source` (project clip index `sourceClip`), with no fills yet.
// Throws std::invalid_argument for bad parameters, std::runtime_error if the flow diverges.
GeneratedVariation generateVariation(const Clip& source, int sourceClip,
                                     const VariationParameters& parameters, std::string name);

// The variation as it plays: source frames in `order` (placed as parameters.placement says),
// then each fill's frames in place of output frames [begin, end). Throws std::out_of_range if
// an order entry is not a frame of `source`, std::invalid_argument if a fill's joint count
// differs from the skeleton's or the placement is unknown.
Clip playVariation(const Clip& source, const ProjectVariation& variation);

// `ordered` (one frame per output frame of the unfilled order) with `fills` (sorted, disjoint)
// spliced in: each fill's frames in place of [begin, end), and every frame after a fill with a
// floor `shift` moved by it (the root translation of joint 0). playVariation and
// chaoreo-cli smooth both build their result with it.
Clip spliceFills(const Clip& ordered, const std::vector<ProjectFill>& fills);

// Output frame `frame` of the unfilled order -> frame of playVariation's clip (fills may change
// the length). Frames inside a fill map to the fill's first frame.
int playedFrameOf(const ProjectVariation& variation, int frame);

// Whether output frames [begin, end) overlap an accepted fill.
bool overlapsFill(const ProjectVariation& variation, int begin, int end);
// Inserts keeping fills sorted by begin; returns its position. Throws std::invalid_argument
// when it overlaps an existing fill.
int insertFill(ProjectVariation& variation, ProjectFill fill);

}  // namespace chaoreo
