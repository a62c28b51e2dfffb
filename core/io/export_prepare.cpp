#include "core/io/export_prepare.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/io/export_resample.h"

namespace chaoreo {

namespace {

void scaleLengths(Clip& clip, double scale) {
  for (Joint& joint : clip.skeleton.joints) joint.offset *= scale;
  for (EndSite& site : clip.skeleton.endSites) site.offset *= scale;
  for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
    if (!clip.motion.hasTranslation(j)) continue;
    for (Eigen::Vector3d& t : clip.motion.translations(j)) t *= scale;
  }
}

// Rotates the whole figure by `turn` about the world origin: only root joints change,
// because everything below them is expressed in their frames.
void turnRoots(Clip& clip, const Eigen::Quaterniond& turn) {
  for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
    if (clip.skeleton.joints[j].parent >= 0) continue;
    clip.skeleton.joints[j].offset = turn * clip.skeleton.joints[j].offset;
    for (Eigen::Quaterniond& q : clip.motion.rotations(j)) q = (turn * q).normalized();
    if (!clip.motion.hasTranslation(j)) continue;
    for (Eigen::Vector3d& t : clip.motion.translations(j)) t = turn * t;
  }
}

}  // namespace

void validateExportOptions(const Clip& clip, const ExportOptions& options) {
  const int frames = clip.motion.frameCount();
  if (frames == 0) throw std::invalid_argument("the clip has no frames to export");
  if (options.range) {
    const FrameSpan& r = *options.range;
    if (r.begin < 0 || r.end > frames || r.begin >= r.end) {
      throw std::invalid_argument(
          fmt::format("frame range [{}, {}) is empty or outside the clip (frames 0..{})", r.begin,
                      r.end, frames - 1));
    }
  }
  if (options.framesPerSecond) {
    const double fps = *options.framesPerSecond;
    if (!std::isfinite(fps) || fps <= 0.0 || fps > 10000.0) {
      throw std::invalid_argument(fmt::format("frame rate must be in (0, 10000], got {}", fps));
    }
  }
  if (!std::isfinite(options.scale) || options.scale <= 0.0) {
    throw std::invalid_argument(
        fmt::format("scale must be a positive number, got {}", options.scale));
  }
}

Clip prepareClipForExport(const Clip& clip, const ExportOptions& options) {
  validateExportOptions(clip, options);
  Clip out = options.range ? sliceClip(clip, options.range->begin, options.range->end) : clip;
  out.warnings = clip.warnings;
  if (options.framesPerSecond) out = resampleClip(out, *options.framesPerSecond);
  if (options.scale != 1.0) scaleLengths(out, options.scale);
  if (options.sourceUp == UpAxis::Z) {
    turnRoots(out, Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX())));
  }
  return out;
}

}  // namespace chaoreo
