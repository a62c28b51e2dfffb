#include "core/inbetween/evaluation_window.h"

#include <cmath>
#include <stdexcept>

namespace chaoreo {

void normaliseWindow(const Skeleton& skeleton, Motion& motion, int facingFrame) {
  if (motion.frameCount() == 0 || skeleton.jointCount() == 0) return;
  constexpr int kRoot = 0;
  const bool hasRootTrack = motion.hasTranslation(kRoot);
  if (hasRootTrack) {
    auto track = motion.translations(kRoot);
    double meanX = 0.0;
    double meanZ = 0.0;
    for (const auto& t : track) {
      meanX += t.x();
      meanZ += t.z();
    }
    meanX /= static_cast<double>(track.size());
    meanZ /= static_cast<double>(track.size());
    for (auto& t : track) {
      t.x() -= meanX;
      t.z() -= meanZ;
    }
  }
  // The root has no parent, so its local rotation is its global one.
  Eigen::Vector3d forward = motion.rotation(kRoot, facingFrame) * Eigen::Vector3d::UnitZ();
  forward.y() = 0.0;
  if (forward.norm() < 1e-9) return;  // facing straight up or down: no heading to unify
  const double heading = std::atan2(-forward.z(), forward.x());  // angle about +y from +x
  const Eigen::Quaterniond unturn(Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitY()));
  for (auto& q : motion.rotations(kRoot)) q = unturn * q;
  if (hasRootTrack) {
    for (auto& t : motion.translations(kRoot)) t = unturn * t;
  }
}

std::vector<EvaluationWindow> extractWindows(const Clip& clip, const WindowSettings& settings) {
  if (settings.length <= 0 || settings.stride <= 0) {
    throw std::invalid_argument("extractWindows: length and stride must be positive");
  }
  if (settings.contextFrames < 1 || settings.contextFrames > settings.length) {
    throw std::invalid_argument("extractWindows: contextFrames must lie in [1, length]");
  }
  std::vector<EvaluationWindow> windows;
  const int frames = clip.motion.frameCount();
  for (int start = 0; start + settings.length < frames; start += settings.stride) {
    EvaluationWindow w;
    w.clipName = clip.name;
    w.firstFrame = start;
    w.motion = sliceClip(clip, start, start + settings.length).motion;
    normaliseWindow(clip.skeleton, w.motion, settings.contextFrames - 1);
    windows.push_back(std::move(w));
  }
  return windows;
}

}  // namespace chaoreo
