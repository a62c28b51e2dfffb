#pragma once
// The usual beat-tracking score (MIREX; mir_eval.beat.f_measure): estimated and reference beats
// are matched one to one within +-window seconds; precision = matched / estimated, recall =
// matched / reference, F = 2PR / (P + R). mir_eval also ignores beats in the first 5 s, where
// every tracker is still listening; `ignoreBefore` does the same (0 scores everything).

#include <span>

namespace chaoreo {

struct BeatScore {
  int reference = 0;
  int estimated = 0;
  int matched = 0;
  double precision = 0.0;
  double recall = 0.0;
  double fMeasure = 0.0;
  double meanAbsErrorSeconds = 0.0;  // over matched pairs
};

// Both spans sorted increasing. Greedy nearest matching (both sequences are sorted and beats
// are far further apart than the window, so it equals the optimal matching).
BeatScore scoreBeats(std::span<const double> reference, std::span<const double> estimated,
                     double window = 0.07, double ignoreBefore = 0.0);

}  // namespace chaoreo
