#include "core/audio/beat_grid.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace chaoreo {

int BeatGrid::countOf(int beatIndex) const {
  const int k = (beatIndex - oneBeat) % 8;
  return (k < 0 ? k + 8 : k) + 1;
}

std::optional<int> BeatGrid::nearestBeat(double danceSeconds, double maxDistance) const {
  if (beatTimes.empty()) return std::nullopt;
  const double t = danceSeconds + offsetSeconds;
  const auto it = std::lower_bound(beatTimes.begin(), beatTimes.end(), t);
  int best = static_cast<int>(it - beatTimes.begin());
  if (best == static_cast<int>(beatTimes.size()) ||
      (best > 0 && t - beatTimes[static_cast<std::size_t>(best - 1)] <
                       beatTimes[static_cast<std::size_t>(best)] - t))
    --best;
  if (std::abs(beatTimes[static_cast<std::size_t>(best)] - t) > maxDistance) return std::nullopt;
  return best;
}

std::optional<int> BeatGrid::nearestBeatFrame(int frame, double frameTime,
                                              double maxDistance) const {
  const auto beat = nearestBeat(frame * frameTime, maxDistance);
  if (!beat) return std::nullopt;
  return static_cast<int>(std::lround(danceTime(*beat) / frameTime));
}

std::optional<CutOn> CutOn::parse(const std::string& text) {
  if (text == "beat") return CutOn{Kind::Beat, 1};
  if (text == "count1") return CutOn{Kind::CountOne, 8};
  if (text.rfind("counts:", 0) == 0) {
    int n = 0;
    const char* begin = text.data() + 7;
    const char* end = text.data() + text.size();
    const auto [p, ec] = std::from_chars(begin, end, n);
    if (ec != std::errc() || p != end || begin == end || n < 1 || n > 64) return std::nullopt;
    return CutOn{Kind::EveryCounts, n};
  }
  return std::nullopt;
}

std::string CutOn::name() const {
  switch (kind) {
    case Kind::Beat:
      return "beat";
    case Kind::CountOne:
      return "count1";
    case Kind::EveryCounts:
      return "counts:" + std::to_string(counts);
  }
  return "beat";
}

std::vector<BeatFrame> beatFrames(const BeatGrid& grid, double frameTime, int frameCount) {
  std::vector<BeatFrame> out;
  if (!(frameTime > 0.0)) return out;
  for (std::size_t i = 0; i < grid.beatTimes.size(); ++i) {
    const double f = std::round((grid.beatTimes[i] - grid.offsetSeconds) / frameTime);
    if (f < 0.0 || f >= frameCount) continue;
    const int frame = static_cast<int>(f);
    if (!out.empty() && out.back().frame == frame) continue;
    out.push_back({frame, static_cast<int>(i)});
  }
  return out;
}

std::vector<BeatFrame> cutFrames(const BeatGrid& grid, const CutOn& cutOn, double frameTime,
                                 int frameCount) {
  std::vector<BeatFrame> all = beatFrames(grid, frameTime, frameCount);
  if (cutOn.kind == CutOn::Kind::Beat) return all;
  const int every = cutOn.kind == CutOn::Kind::CountOne ? 8 : cutOn.counts;
  std::erase_if(all, [&](const BeatFrame& b) {
    const int k = (b.beat - grid.oneBeat) % every;
    return k != 0;
  });
  return all;
}

}  // namespace chaoreo
