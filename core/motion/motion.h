#pragma once
// The animated part of a clip: per frame, a local unit quaternion per joint and a local
// translation for each joint that has position channels. Storage is joint-major (all
// frames of joint 0, then joint 1, ...) because every algorithm walks one joint over time.

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "core/motion/posture.h"
#include "core/motion/skeleton.h"

namespace chaoreo {

class Motion {
 public:
  Motion() = default;
  // Zero-filled storage for `frames` frames of `skeleton` (identity rotations, rest offsets).
  Motion(const Skeleton& skeleton, int frames, double frameTime);

  int frameCount() const { return frameCount_; }
  int jointCount() const { return jointCount_; }
  double frameTime() const { return frameTime_; }
  void setFrameTime(double seconds) { frameTime_ = seconds; }
  double duration() const { return frameCount_ * frameTime_; }

  // All frames of one joint: rotations(j)[f].
  std::span<Eigen::Quaterniond> rotations(int joint);
  std::span<const Eigen::Quaterniond> rotations(int joint) const;
  Eigen::Quaterniond& rotation(int joint, int frame) { return rotations(joint)[frame]; }
  const Eigen::Quaterniond& rotation(int joint, int frame) const { return rotations(joint)[frame]; }

  // Joints with position channels have a translation track; others use their OFFSET.
  bool hasTranslation(int joint) const { return translationTrack_[joint] >= 0; }
  std::span<Eigen::Vector3d> translations(int joint);
  std::span<const Eigen::Vector3d> translations(int joint) const;

  // Local translation of `joint` at `frame`, whichever way it is stored.
  Eigen::Vector3d localTranslation(const Skeleton& skeleton, int joint, int frame) const;

  // The whole body at one frame, for forward kinematics and rendering.
  Posture posture(const Skeleton& skeleton, int frame) const;
  void setPosture(int frame, const Posture& posture);

  // Flips q_t to -q_t wherever dot(q_{t-1}, q_t) < 0 so that every joint's curve is
  // sign-continuous (interpolation and distances rely on it).
  void makeSignContinuous();

 private:
  int frameCount_ = 0;
  int jointCount_ = 0;
  double frameTime_ = 1.0 / 30.0;
  std::vector<Eigen::Quaterniond> rotations_;
  std::vector<int> translationTrack_;  // per joint: track index or -1
  std::vector<Eigen::Vector3d> translations_;
};

// A skeleton with its motion and where it came from: what the editor and CLI load.
struct Clip {
  std::string name;
  std::string sourcePath;
  Skeleton skeleton;
  Motion motion;
  std::vector<std::string> warnings;
};

// A copy of frames [begin, end) of `clip`.
Clip sliceClip(const Clip& clip, int begin, int end);

}  // namespace chaoreo
