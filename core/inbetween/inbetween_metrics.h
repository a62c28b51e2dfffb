#pragma once
// The three in-betweening metrics of the LaFAN1 benchmark, as its evaluation code computes
// them (Harvey et al. 2020, `lafan1/benchmarks.py`; NPSS after Gopalakrishnan et al. 2019).
// Each compares a predicted GlobalMotion with the ground truth over the same frames.

#include <vector>

#include "core/inbetween/global_motion.h"

namespace chaoreo {

// Sum over frames of the L2 norm of the difference of all global quaternions of a frame
// (4 x joints numbers, no sign canonicalisation). Divide by frames for L2Q. Requires equal shapes
// (throws std::invalid_argument otherwise), as do all functions below.
double sumOfFrameQuaternionErrors(const GlobalMotion& predicted, const GlobalMotion& truth);

// Per coordinate (3 per joint) mean and standard deviation of global positions over the frames
// of the training windows. A coordinate whose deviation is below 1e-9 gets 1 (no scaling)
// rather than dividing by zero.
struct PositionStatistics {
  std::vector<double> mean;
  std::vector<double> stddev;
};
PositionStatistics positionStatistics(const std::vector<GlobalMotion>& training);

// Sum over frames of the L2 norm of the z-scored global position difference of a frame.
double sumOfFramePositionErrors(const GlobalMotion& predicted, const GlobalMotion& truth,
                                const PositionStatistics& statistics);

// Normalized Power Spectrum Similarity over a batch of sequences: for every sequence and every
// quaternion component, power = (real part of the DFT over time)^2, normalised to sum 1; the
// earth mover's distance between the cumulative normalised powers of prediction and truth,
// averaged over all sequences and components weighted by the truth's total power.
class NpssAccumulator {
 public:
  void add(const GlobalMotion& predicted, const GlobalMotion& truth);
  // 0 when nothing with power was added.
  double value() const;

 private:
  double weightedDistance_ = 0.0;
  double totalWeight_ = 0.0;
};

// Averages over a batch: L2Q and L2P as the protocol reports them (mean over sequences and frames).
struct InbetweenScores {
  double l2q = 0.0;
  double l2p = 0.0;
  double npss = 0.0;
};
class InbetweenScoreAccumulator {
 public:
  explicit InbetweenScoreAccumulator(PositionStatistics statistics)
      : statistics_(std::move(statistics)) {}
  void add(const GlobalMotion& predicted, const GlobalMotion& truth);
  int sequences() const { return sequences_; }
  InbetweenScores scores() const;

 private:
  PositionStatistics statistics_;
  double quaternionErrors_ = 0.0;
  double positionErrors_ = 0.0;
  long frames_ = 0;
  int sequences_ = 0;
  NpssAccumulator npss_;
};

}  // namespace chaoreo
