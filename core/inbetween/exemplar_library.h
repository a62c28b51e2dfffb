#pragma once
// The training corpus as the fill reads it (docs/search.md, "Exemplar fill"): every frame of
// every training clip with each modelled joint's vocabulary state, the running sum of the
// grammar's edge weights -log P(r|q) along each joint's observed walk, and per joint and state
// the frames that were in that state. Built once per grammar and corpus; immutable.

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/motion/motion.h"

namespace chaoreo {

// The heading about +y of a root rotation: the angle of its +z axis on the floor.
double headingOf(const Eigen::Quaterniond& rootRotation);

// Rotation per frame from a to b in the parent's frame (b = step * a), as a rotation vector.
Eigen::Vector3d rotationStep(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

struct ExemplarFrame {
  int take = 0;
  int frame = 0;
};

struct ExemplarTake {
  int frames = 0;
  std::vector<std::vector<Eigen::Quaterniond>> rotations;  // [joint][frame], sign-continuous
  std::vector<Eigen::Vector3d> root;                       // root translation per frame
  std::vector<double> heading;  // per frame: where the root's +z points on the floor (about +y)
  std::vector<std::vector<int>> states;  // [joint][frame], -1 unmodelled
  // [joint][frame]: rotationStep(frame - 1, frame), zero at frame 0. Kept because matching a
  // walk compares every candidate frame's velocity with the context's, for every joint.
  std::vector<std::vector<Eigen::Vector3d>> steps;
  // [joint][frame]: sum of w(state f, state f+1) over frames before `frame` (staying costs the
  // self-loop's weight); 0 for unmodelled joints. A walk's -log P is a difference of two.
  std::vector<std::vector<double>> walkWeight;
};

class ExemplarLibrary {
 public:
  ExemplarLibrary() = default;
  // Clips must have the model's skeleton and the rate the fills will be made at (the frame
  // time of the first clip is kept). Throws std::invalid_argument for a clip whose joint count
  // differs from the model's.
  ExemplarLibrary(const GrammarModel& model, std::span<const Clip> clips);
  // The same from clips held elsewhere (no copy of their motion).
  ExemplarLibrary(const GrammarModel& model, std::span<const Clip* const> clips);

  bool empty() const { return takes_.empty(); }
  double frameTime() const { return frameTime_; }
  const std::vector<ExemplarTake>& takes() const { return takes_; }
  // Frames of the corpus where `joint` was in `state` (empty for an unmodelled joint).
  std::span<const ExemplarFrame> framesIn(int joint, int state) const;
  long long frameCount() const { return frameCount_; }

 private:
  double frameTime_ = 1.0 / 30.0;
  long long frameCount_ = 0;
  std::vector<ExemplarTake> takes_;
  std::vector<std::vector<std::vector<ExemplarFrame>>> byState_;  // [joint][state]
};

}  // namespace chaoreo
