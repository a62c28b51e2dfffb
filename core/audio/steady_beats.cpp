#include "core/audio/steady_beats.h"

#include <algorithm>
#include <cmath>

namespace chaoreo {

BeatGrid steadyBeats(double anchorSeconds, double bpm, double durationSeconds,
                     double offsetSeconds) {
  BeatGrid grid;
  grid.offsetSeconds = offsetSeconds;
  if (!(bpm > 0.0) || !(durationSeconds > 0.0)) return grid;
  const double period = 60.0 / bpm;
  // The first beat at or after 0 s that is a whole number of periods from the anchor.
  const long long first = static_cast<long long>(std::ceil(-anchorSeconds / period - 1e-9));
  const long long last =
      static_cast<long long>(std::floor((durationSeconds - anchorSeconds) / period + 1e-9));
  for (long long k = first; k <= last; ++k) grid.beatTimes.push_back(anchorSeconds + k * period);
  // The anchor's own index (or the beat it would be, when it lies outside the sound).
  grid.oneBeat =
      static_cast<int>(std::clamp<long long>(-first, 0, std::max<long long>(last - first, 0)));
  return grid;
}

double tappedTempo(const std::vector<double>& tapSeconds, double resetSeconds) {
  std::size_t begin = 0;
  for (std::size_t i = 1; i < tapSeconds.size(); ++i) {
    if (tapSeconds[i] - tapSeconds[i - 1] > resetSeconds) begin = i;
  }
  if (tapSeconds.size() - begin < 4) return 0.0;
  std::vector<double> intervals;
  for (std::size_t i = begin + 1; i < tapSeconds.size(); ++i)
    intervals.push_back(tapSeconds[i] - tapSeconds[i - 1]);
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  const double median = intervals[intervals.size() / 2];
  return median > 0.0 ? 60.0 / median : 0.0;
}

}  // namespace chaoreo
