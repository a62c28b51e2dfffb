#include "core/motion/motion.h"

#include <cassert>

namespace chaoreo {

Motion::Motion(const Skeleton& skeleton, int frames, double frameTime)
    : frameCount_(frames),
      jointCount_(skeleton.jointCount()),
      frameTime_(frameTime),
      rotations_(static_cast<std::size_t>(frames) * skeleton.joints.size(),
                 Eigen::Quaterniond::Identity()),
      translationTrack_(skeleton.joints.size(), -1) {
  int tracks = 0;
  for (int j = 0; j < jointCount_; ++j) {
    if (skeleton.hasPositionChannels(j)) translationTrack_[j] = tracks++;
  }
  translations_.resize(static_cast<std::size_t>(tracks) * frames);
  for (int j = 0; j < jointCount_; ++j) {
    if (translationTrack_[j] < 0) continue;
    for (auto& t : translations(j)) t = skeleton.joints[j].offset;
  }
}

std::span<Eigen::Quaterniond> Motion::rotations(int joint) {
  assert(joint >= 0 && joint < jointCount_);
  return {rotations_.data() + static_cast<std::size_t>(joint) * frameCount_,
          static_cast<std::size_t>(frameCount_)};
}

std::span<const Eigen::Quaterniond> Motion::rotations(int joint) const {
  assert(joint >= 0 && joint < jointCount_);
  return {rotations_.data() + static_cast<std::size_t>(joint) * frameCount_,
          static_cast<std::size_t>(frameCount_)};
}

std::span<Eigen::Vector3d> Motion::translations(int joint) {
  const int track = translationTrack_[joint];
  assert(track >= 0);
  return {translations_.data() + static_cast<std::size_t>(track) * frameCount_,
          static_cast<std::size_t>(frameCount_)};
}

std::span<const Eigen::Vector3d> Motion::translations(int joint) const {
  const int track = translationTrack_[joint];
  assert(track >= 0);
  return {translations_.data() + static_cast<std::size_t>(track) * frameCount_,
          static_cast<std::size_t>(frameCount_)};
}

Eigen::Vector3d Motion::localTranslation(const Skeleton& skeleton, int joint, int frame) const {
  if (hasTranslation(joint)) return translations(joint)[frame];
  return skeleton.joints[joint].offset;
}

Posture Motion::posture(const Skeleton& skeleton, int frame) const {
  Posture p;
  p.rotations.resize(jointCount_);
  p.translations.resize(jointCount_);
  for (int j = 0; j < jointCount_; ++j) {
    p.rotations[j] = rotation(j, frame);
    p.translations[j] = localTranslation(skeleton, j, frame);
  }
  return p;
}

void Motion::setPosture(int frame, const Posture& posture) {
  for (int j = 0; j < jointCount_; ++j) {
    rotation(j, frame) = posture.rotations[j];
    if (hasTranslation(j)) translations(j)[frame] = posture.translations[j];
  }
}

void Motion::makeSignContinuous() {
  for (int j = 0; j < jointCount_; ++j) {
    auto track = rotations(j);
    for (std::size_t f = 1; f < track.size(); ++f) {
      if (track[f - 1].dot(track[f]) < 0.0) track[f].coeffs() = -track[f].coeffs();
    }
  }
}

Clip sliceClip(const Clip& clip, int begin, int end) {
  Clip out;
  out.name = clip.name;
  out.sourcePath = clip.sourcePath;
  out.skeleton = clip.skeleton;
  out.motion = Motion(clip.skeleton, end - begin, clip.motion.frameTime());
  for (int f = begin; f < end; ++f) out.motion.setPosture(f - begin, clip.motion.posture(clip.skeleton, f));
  return out;
}

}  // namespace chaoreo
