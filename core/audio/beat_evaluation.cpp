#include "core/audio/beat_evaluation.h"

#include <cmath>
#include <vector>

namespace chaoreo {

BeatScore scoreBeats(std::span<const double> reference, std::span<const double> estimated,
                     double window, double ignoreBefore) {
  std::vector<double> ref, est;
  for (double t : reference)
    if (t >= ignoreBefore) ref.push_back(t);
  for (double t : estimated)
    if (t >= ignoreBefore) est.push_back(t);
  BeatScore s;
  s.reference = static_cast<int>(ref.size());
  s.estimated = static_cast<int>(est.size());
  double errorSum = 0.0;
  std::size_t j = 0;
  for (double r : ref) {
    while (j < est.size() && est[j] < r - window) ++j;  // estimates too early for r and later
    if (j < est.size() && std::abs(est[j] - r) <= window) {
      // Take the closer of est[j] and est[j+1] (both may be inside the window).
      if (j + 1 < est.size() && std::abs(est[j + 1] - r) < std::abs(est[j] - r)) ++j;
      errorSum += std::abs(est[j] - r);
      ++s.matched;
      ++j;
    }
  }
  if (s.estimated > 0) s.precision = static_cast<double>(s.matched) / s.estimated;
  if (s.reference > 0) s.recall = static_cast<double>(s.matched) / s.reference;
  if (s.precision + s.recall > 0)
    s.fMeasure = 2.0 * s.precision * s.recall / (s.precision + s.recall);
  if (s.matched > 0) s.meanAbsErrorSeconds = errorSum / s.matched;
  return s;
}

}  // namespace chaoreo
