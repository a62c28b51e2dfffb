#pragma once
// What a dancer sees in a filled gap, beside the LaFAN1 errors (docs/search.md, "What a dancer
// sees"): feet that slide while planted, a jolt where the fill joins the known motion, jerky
// motion inside the fill, and postures the corpus never holds. Each is computed the same way for
// the prediction and for the ground truth over the same frames, so the truth's own figure is the
// reference (real motion has some of each: mocap feet creep, real dancers accelerate).
//
// Lengths are in body heights (the skeleton's rest height), time in seconds of the evaluated
// rate; all positions are global (forward kinematics).

#include <vector>

#include "core/inbetween/gap.h"
#include "core/inbetween/global_motion.h"
#include "core/motion/motion.h"

namespace chaoreo {

struct DancerMetricSettings {
  // A foot is planted at a gap frame when, in the ground truth, its ankle is no higher than
  // `contactHeight` body heights above that ankle's lowest point in the window and moves
  // horizontally slower than `contactSpeed` body heights per second (from the frame before).
  double contactHeight = 0.03;
  double contactSpeed = 0.2;
};

struct DancerScores {
  // Mean horizontal ankle speed over the truth's planted (foot, gap frame) pairs, heights/s.
  double footSkate = 0.0;
  // Mean over joints and the two seams of |v_out - v_in|, heights/s: at the start v_in is the
  // context's last step (before-1 -> before) and v_out the fill's first (before -> before+1);
  // at the end v_in is the fill's last step (after-1 -> after) and v_out the truth's next
  // (after -> after+1), which no method sees.
  double seamVelocityJump = 0.0;
  // Mean over joints and frames of |p(f+1) - 3 p(f) + 3 p(f-1) - p(f-2)|, heights/s^3, for the
  // frames f = before+1 .. after-1 (every stencil touches the fill, reads no frame past after).
  double jerk = 0.0;
  // Mean over gap frames of the RMS angle (degrees) over moving joints between the frame's
  // local rotations and those of its nearest training posture (NearestPostureIndex).
  double nearestTrainingDeg = 0.0;
  long plantedFootFrames = 0;  // how many (foot, frame) pairs footSkate averages
};

// The training postures to compare fills with: every frame's local rotations of the joints
// that move in the training clips (more than 0.5 degrees from their first frame), root
// excluded (its rotation holds heading and tilt in the room), sign-canonicalised (w >= 0).
class NearestPostureIndex {
 public:
  NearestPostureIndex() = default;
  explicit NearestPostureIndex(const std::vector<Clip>& training);

  // RMS over the moving joints of the angle (degrees) to the training posture nearest by
  // chordal distance (sum over joints of 1 - |q . q'|, which orders like the angles and needs
  // no trigonometry per pair). 0 when there are no training frames or no moving joints.
  double distanceDeg(const Posture& posture) const;
  int movingJoints() const { return static_cast<int>(joints_.size()); }

 private:
  std::vector<int> joints_;
  std::vector<double> features_;  // frame-major, 4 per moving joint
  int frames_ = 0;
};

// Accumulates DancerScores over windows, for a prediction and the truth at once.
class DancerMetricAccumulator {
 public:
  DancerMetricAccumulator(const Skeleton& skeleton, double framesPerSecond,
                          const NearestPostureIndex* nearest, DancerMetricSettings settings = {});

  // `predicted` holds frames 0..gap.after of the window (context, fill, target) and `truth`
  // frames 0..gap.after+1 (one past the target); both global. `predictedMotion` and
  // `truthMotion` are the same windows' local postures (for the nearest-posture distance).
  // Requires gap.before >= 1. Throws std::invalid_argument for shapes that do not fit.
  void add(const GlobalMotion& predicted, const GlobalMotion& truth, const Motion& predictedMotion,
           const Motion& truthMotion, const Gap& gap);

  DancerScores predicted() const { return finish(predicted_); }
  DancerScores truth() const { return finish(truth_); }

 private:
  struct Sums {
    double skate = 0.0, seam = 0.0, jerk = 0.0, nearest = 0.0;
    long planted = 0, seams = 0, jerks = 0, nearestFrames = 0;
  };
  DancerScores finish(const Sums& s) const;

  std::vector<int> ankles_;
  double height_ = 1.0;
  double fps_ = 30.0;
  const NearestPostureIndex* nearest_ = nullptr;
  DancerMetricSettings settings_;
  Sums predicted_;
  Sums truth_;
};

}  // namespace chaoreo
