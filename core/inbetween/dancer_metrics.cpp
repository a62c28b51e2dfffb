#include "core/inbetween/dancer_metrics.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/inbetween/leg_ik.h"

namespace chaoreo {

namespace {

Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) {
  return q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
}

double horizontal(const Eigen::Vector3d& v) {
  return std::hypot(v.x(), v.z());
}

}  // namespace

NearestPostureIndex::NearestPostureIndex(const std::vector<Clip>& training) {
  if (training.empty()) return;
  const int joints = training.front().skeleton.jointCount();
  const double threshold = 0.5 * std::numbers::pi / 180.0;
  for (int j = 1; j < joints; ++j) {
    bool moves = false;
    for (const Clip& clip : training) {
      if (clip.skeleton.jointCount() != joints || clip.motion.frameCount() == 0) continue;
      const auto r = clip.motion.rotations(j);
      for (const auto& q : r) {
        if (q.angularDistance(r[0]) > threshold) {
          moves = true;
          break;
        }
      }
      if (moves) break;
    }
    if (moves) joints_.push_back(j);
  }
  for (const Clip& clip : training) {
    if (clip.skeleton.jointCount() != joints) continue;
    for (int f = 0; f < clip.motion.frameCount(); ++f, ++frames_) {
      for (int j : joints_) {
        const Eigen::Quaterniond q = canonical(clip.motion.rotation(j, f));
        features_.insert(features_.end(), {q.w(), q.x(), q.y(), q.z()});
      }
    }
  }
}

double NearestPostureIndex::distanceDeg(const Posture& posture) const {
  const std::size_t n = joints_.size();
  if (frames_ == 0 || n == 0) return 0.0;
  std::vector<double> query;
  query.reserve(4 * n);
  for (int j : joints_) {
    const Eigen::Quaterniond q = canonical(posture.rotations[static_cast<std::size_t>(j)]);
    query.insert(query.end(), {q.w(), q.x(), q.y(), q.z()});
  }
  double best = std::numeric_limits<double>::max();
  int bestFrame = 0;
  for (int f = 0; f < frames_; ++f) {
    const double* row = features_.data() + static_cast<std::size_t>(f) * 4 * n;
    double chordal = 0.0;
    for (std::size_t k = 0; k < n && chordal < best; ++k) {
      const double dot = row[4 * k] * query[4 * k] + row[4 * k + 1] * query[4 * k + 1] +
                         row[4 * k + 2] * query[4 * k + 2] + row[4 * k + 3] * query[4 * k + 3];
      chordal += 1.0 - std::abs(dot);
    }
    if (chordal < best) {
      best = chordal;
      bestFrame = f;
    }
  }
  const double* row = features_.data() + static_cast<std::size_t>(bestFrame) * 4 * n;
  double sumSquares = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dot = std::min(
        1.0, std::abs(row[4 * k] * query[4 * k] + row[4 * k + 1] * query[4 * k + 1] +
                      row[4 * k + 2] * query[4 * k + 2] + row[4 * k + 3] * query[4 * k + 3]));
    const double angle = 2.0 * std::acos(dot);
    sumSquares += angle * angle;
  }
  return std::sqrt(sumSquares / static_cast<double>(n)) * 180.0 / std::numbers::pi;
}

DancerMetricAccumulator::DancerMetricAccumulator(const Skeleton& skeleton, double framesPerSecond,
                                                 const NearestPostureIndex* nearest,
                                                 DancerMetricSettings settings)
    : fps_(framesPerSecond), nearest_(nearest), settings_(settings) {
  for (const LegChain& leg : findLegChains(skeleton)) ankles_.push_back(leg.ankle);
  const double h = skeleton.restHeight();
  height_ = h > 0.0 ? h : 1.0;
}

void DancerMetricAccumulator::add(const GlobalMotion& predicted, const GlobalMotion& truth,
                                  const Motion& predictedMotion, const Motion& truthMotion,
                                  const Gap& gap) {
  if (gap.before < 1 || predicted.frames < gap.after + 1 || truth.frames < gap.after + 2 ||
      predicted.joints != truth.joints || predictedMotion.frameCount() < gap.after ||
      truthMotion.frameCount() < gap.after) {
    throw std::invalid_argument("dancer metrics: the windows do not cover the gap and its seams");
  }
  const int joints = truth.joints;
  const double speed = fps_ / height_;  // one frame's displacement -> heights per second

  // Feet planted in the truth.
  for (int ankle : ankles_) {
    double lowest = std::numeric_limits<double>::max();
    for (int f = 0; f < truth.frames; ++f) lowest = std::min(lowest, truth.position(f, ankle).y());
    for (int f = gap.before + 1; f < gap.after; ++f) {
      const double truthSpeed =
          horizontal(truth.position(f, ankle) - truth.position(f - 1, ankle)) * speed;
      const double heightAbove = (truth.position(f, ankle).y() - lowest) / height_;
      if (heightAbove > settings_.contactHeight || truthSpeed > settings_.contactSpeed) continue;
      predicted_.skate +=
          horizontal(predicted.position(f, ankle) - predicted.position(f - 1, ankle)) * speed;
      truth_.skate += truthSpeed;
      ++predicted_.planted;
      ++truth_.planted;
    }
  }

  const auto seamsAndJerk = [&](const GlobalMotion& m, Sums& sums) {
    for (int j = 0; j < joints; ++j) {
      const auto p = [&](int f) { return m.position(f, j); };
      // v_in and v_out at the start (the context's last step, the fill's first) ...
      sums.seam +=
          ((p(gap.before + 1) - p(gap.before)) - (p(gap.before) - p(gap.before - 1))).norm() *
          speed;
      // ... and at the end (the fill's last step, the truth's step after the target).
      const Eigen::Vector3d next = truth.position(gap.after + 1, j) - truth.position(gap.after, j);
      sums.seam += (next - (p(gap.after) - p(gap.after - 1))).norm() * speed;
      sums.seams += 2;
      for (int f = gap.before + 1; f < gap.after; ++f) {
        if (f - 2 < 0) continue;
        sums.jerk += (p(f + 1) - 3.0 * p(f) + 3.0 * p(f - 1) - p(f - 2)).norm() * fps_ * fps_ *
                     fps_ / height_;
        ++sums.jerks;
      }
    }
  };
  seamsAndJerk(predicted, predicted_);
  seamsAndJerk(truth, truth_);

  if (nearest_ != nullptr && nearest_->movingJoints() > 0) {
    for (int f = gap.before + 1; f < gap.after; ++f) {
      Posture p;
      Posture t;
      for (int j = 0; j < predictedMotion.jointCount(); ++j) {
        p.rotations.push_back(predictedMotion.rotation(j, f));
        t.rotations.push_back(truthMotion.rotation(j, f));
      }
      predicted_.nearest += nearest_->distanceDeg(p);
      truth_.nearest += nearest_->distanceDeg(t);
      ++predicted_.nearestFrames;
      ++truth_.nearestFrames;
    }
  }
}

DancerScores DancerMetricAccumulator::finish(const Sums& s) const {
  DancerScores out;
  if (s.planted > 0) out.footSkate = s.skate / static_cast<double>(s.planted);
  if (s.seams > 0) out.seamVelocityJump = s.seam / static_cast<double>(s.seams);
  if (s.jerks > 0) out.jerk = s.jerk / static_cast<double>(s.jerks);
  if (s.nearestFrames > 0)
    out.nearestTrainingDeg = s.nearest / static_cast<double>(s.nearestFrames);
  out.plantedFootFrames = s.planted;
  return out;
}

}  // namespace chaoreo
