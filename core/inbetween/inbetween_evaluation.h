#pragma once
// The LaFAN1 in-betweening protocol (algorithms.md section 6, docs/search.md) on any corpus
// with one skeleton: training windows give the position statistics, test windows are cut
// into context + gap + target for each transition length, every method fills the gap, and
// L2Q, L2P and NPSS compare its frames with the truth.

#include <functional>
#include <string>
#include <vector>

#include "core/inbetween/dancer_metrics.h"
#include "core/inbetween/evaluation_window.h"
#include "core/inbetween/gap.h"
#include "core/inbetween/inbetween_metrics.h"
#include "core/motion/motion.h"
#include "core/util/progress.h"

namespace chaoreo {

// One way of filling a gap. `motion` holds the context frames and the target frame
// (gap.after is its last frame: nothing after the target is shown); the method writes the
// frames strictly inside the gap. It returns false when it fell short of its own aim (the
// search did not reach its goal), which the table counts; its frames are scored either way.
struct InbetweenMethod {
  std::string name;
  std::function<bool(Motion& motion, const Gap& gap)> fill;
};

struct EvaluationSettings {
  WindowSettings test{.length = 65, .stride = 40, .contextFrames = 10};
  WindowSettings statistics{.length = 50, .stride = 20, .contextFrames = 10};
  std::vector<int> lengths{5, 15, 30, 45};
  DancerMetricSettings dancer;
};

struct EvaluationRow {
  std::string method;
  int length = 0;
  InbetweenScores scores;
  DancerScores dancer;       // what a dancer sees (dancer_metrics.h) in this method's fills
  DancerScores truthDancer;  // the same figures of the ground truth over the same frames
  int windows = 0;
  int complete = 0;           // windows where the method's fill returned true
  double milliseconds = 0.0;  // time spent in the method's fill, summed over windows
};

// Clips must already be at the rate to evaluate at (resampleClip, 30 fps for LaFAN1) and share
// one skeleton. Rows come length-major, then in method order. Throws std::invalid_argument for
// no training or test windows, a length that does not fit a test window (contextFrames +
// length + 2 > test.length: the truth needs one frame past the target for the seam metrics,
// or contextFrames < 2) or clips with different joint counts; Cancelled via `progress`.
struct InbetweenEvaluation {
  const std::vector<Clip>* training = nullptr;
  const std::vector<Clip>* test = nullptr;
  std::vector<InbetweenMethod> methods{};
  EvaluationSettings settings{};
  Progress progress{};
  // Called after each fill with the test window's index, the length, the method's name, the
  // filled frames (context, gap, target) and the whole true window: for figures (null = none).
  std::function<void(int window, int length, const std::string& method, const Motion& filled,
                     const Motion& truth)>
      observe{};

  std::vector<EvaluationRow> run() const;
};

}  // namespace chaoreo
