#pragma once
// Beats of the music laid on the dance's frames, and the 8-count dancers count them in.
//
// Time convention (docs/music.md): `offsetSeconds` is the time in the sound that plays at frame
// 0. A beat at sound time t is at dance time t - offset, frame round((t - offset) / frameTime).
// A positive offset skips the sound's intro; a negative one starts the sound after frame 0.
//
// Counts: beat `oneBeat` is count 1; counts run 1..8 from there (and backwards before it).

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace chaoreo {

struct BeatGrid {
  std::vector<double> beatTimes;  // sound time of each beat, increasing
  double offsetSeconds = 0.0;     // sound time at frame 0
  int oneBeat = 0;                // index of a beat that is count 1

  // Count of beat i, 1..8.
  int countOf(int beatIndex) const;
  // Dance time of beat i.
  double danceTime(int beatIndex) const {
    return beatTimes[static_cast<std::size_t>(beatIndex)] - offsetSeconds;
  }
  // Index of the beat nearest dance time t, or nullopt when there are no beats or the nearest is
  // further than maxDistance seconds.
  std::optional<int> nearestBeat(double danceSeconds, double maxDistance) const;
  // The frame of the beat nearest `frame` (markers and points snapped to the music), or
  // nullopt when no beat is within maxDistance seconds.
  std::optional<int> nearestBeatFrame(int frame, double frameTime, double maxDistance) const;
};

// Which beats a beat-aligned variation may cut on.
struct CutOn {
  enum class Kind { Beat, CountOne, EveryCounts };
  Kind kind = Kind::Beat;
  int counts = 1;  // EveryCounts: every N beats, counting from a "1"

  // "beat", "count1", "counts:N" (N in 1..64); nullopt for anything else.
  static std::optional<CutOn> parse(const std::string& text);
  std::string name() const;
};

struct BeatFrame {
  int frame = 0;
  int beat = 0;  // index into BeatGrid::beatTimes
};

// Frames in [0, frameCount) that hold a beat, one per frame (the first beat when two round to
// the same frame), increasing.
std::vector<BeatFrame> beatFrames(const BeatGrid& grid, double frameTime, int frameCount);

// The subset of beatFrames on which `cutOn` allows a cut.
std::vector<BeatFrame> cutFrames(const BeatGrid& grid, const CutOn& cutOn, double frameTime,
                                 int frameCount);

}  // namespace chaoreo
