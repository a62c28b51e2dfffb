#pragma once
// What a dancer hears while dragging the playhead (scrubbing, docs/music.md): a short snippet
// of the music at the playhead, as in Blender's audio scrubbing, so a step can be put on a
// sound without playing. Snippets are faded in and out (no clicks), played at most every
// `minInterval` of wall time (a fast drag does not pile them up), and only where the playhead
// moved and the music sounds.

#include <optional>
#include <span>
#include <vector>

namespace chaoreo {

struct ScrubSnippetSettings {
  double seconds = 0.08;       // a syllable: long enough to tell a beat from a rest
  double fadeSeconds = 0.006;  // raised-cosine fade at both ends
  // Wall seconds between two snippets: one snippet's length, so that a fast drag never
  // queues sound behind the playhead.
  double minInterval = 0.08;
};

// Mono samples [t, t + seconds) of `samples` (cut at the end of the sound), faded in and out;
// empty when t is outside the sound.
std::vector<float> scrubSnippet(std::span<const float> samples, int sampleRate, double soundSeconds,
                                const ScrubSnippetSettings& settings = {});

// Decides when a drag plays a snippet: call moved() at each playhead move while dragging.
class ScrubThrottle {
 public:
  explicit ScrubThrottle(ScrubSnippetSettings settings = {}) : settings_(settings) {}
  // The sound time to play a snippet of now, or nullopt: too soon after the last one (within
  // minInterval of wall time), or the playhead did not move since it.
  std::optional<double> moved(double wallSeconds, double soundSeconds);
  // A new drag: the next move plays at once.
  void reset() { last_.reset(); }

 private:
  struct Played {
    double wall;
    double sound;
  };
  ScrubSnippetSettings settings_;
  std::optional<Played> last_;
};

}  // namespace chaoreo
