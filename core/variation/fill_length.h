#pragma once
// How a dancer asks for a smoothing fill: how many frames it has and whether it replaces frames
// around the seam or is inserted into it (docs/chaos.md, "Smoothing").

#include <optional>
#include <string>
#include <string_view>

namespace chaoreo {

enum class SmoothingMode {
  KeepLength,  // replace a window of frames around the seam: the dance keeps its length and
               // so stays on its music (default)
  Insert,      // insert the fill between the two frames of the seam: the dance gets longer
};

std::string_view smoothingModeName(SmoothingMode mode);  // "keep-length" | "insert"
std::optional<SmoothingMode> smoothingModeFromName(std::string_view name);

// A natural fill is never shorter than this: a search between two postures that are close in
// the grammar can be a handful of frames, and a whole-body change of posture in under a third
// of a second reads as a jolt (motion graphs blend transitions over 1/3 s, Kovar et al. 2002).
inline constexpr double kMinimumNaturalFillSeconds = 1.0 / 3.0;

// The longest fill asked for in frames (docs/limits.md): 20 s at 120 fps. A fill is a
// transition, not a dance; the limit keeps a typo (--fill-frames 100000) from a search that
// would hold a depth per node for minutes.
inline constexpr int kMaxFillFrames = 2400;

// The fill's length: the search's natural length (at least kMinimumNaturalFillSeconds), or a
// number of frames, or a time in seconds rounded to frames at the clip's rate.
struct FillLength {
  enum class Unit { Natural, Frames, Seconds };
  Unit unit = Unit::Natural;
  double value = 0.0;  // frames (a whole number) or seconds; unused for Natural

  static FillLength natural() { return {}; }
  static FillLength frames(int n) { return {Unit::Frames, static_cast<double>(n)}; }
  static FillLength seconds(double s) { return {Unit::Seconds, s}; }

  // Frames of the fill for a clip with `frameTime` seconds per frame, where the search found a
  // path with `naturalFrames` in-betweens. At least 1.
  int framesFor(double frameTime, int naturalFrames) const;
  // "natural", "24 frames" or "0.5 s".
  std::string describe() const;
  // A sentence naming the problem (negative, zero, not finite, fractional frames, more than
  // kMaxFillFrames frames), or nullopt. Seconds are checked against the limit by framesFor's
  // caller, at the clip's rate.
  std::optional<std::string> validate() const;

  bool operator==(const FillLength&) const = default;
};

// "24" (frames) or "0.5s" (seconds); nullopt when it is neither.
std::optional<FillLength> parseFillLength(std::string_view text);

}  // namespace chaoreo
