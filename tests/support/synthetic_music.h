#pragma once
// Click and drum tracks with known beat times, synthesised for the beat-tracking tests and the
// accuracy figures (tests/benchmarks/beat_accuracy_benchmark.cpp). Deterministic (seeded noise).

#include <limits>
#include <string>
#include <vector>

namespace chaoreo::test {

enum class SynthStyle {
  Click,  // a short 1 kHz tick per beat, 1.5 kHz on count 1 of each bar of 4
  Drums,  // kick on 1 and 3, snare on 2 and 4, closed hi-hat on every eighth (swing applies)
};

struct SynthTrackSpec {
  std::string name;
  SynthStyle style = SynthStyle::Click;
  double bpm = 120.0;
  double endBpm = 0.0;  // > 0: the tempo ramps linearly from bpm to endBpm
  double seconds = 30.0;
  double firstBeat = 0.5;  // seconds of silence before the first beat
  double swing = 0.5;      // where the off-beat eighth sits in the beat: 0.5 straight, 2/3 swung
  double noiseSnrDb = std::numeric_limits<double>::infinity();  // white noise vs the track's RMS
  int sampleRate = 44100;
  unsigned seed = 1;
};

struct SynthTrack {
  SynthTrackSpec spec;
  std::vector<float> samples;     // mono, peak <= 1
  std::vector<double> beatTimes;  // the true beats, seconds
};

SynthTrack synthesizeTrack(const SynthTrackSpec& spec);

// The cases the Done-when asks for: 60..180 bpm clicks and drums, swing, a ramp, noise.
std::vector<SynthTrackSpec> beatTrackingCases();

}  // namespace chaoreo::test
