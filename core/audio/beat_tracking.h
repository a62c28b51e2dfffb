#pragma once
// Tempo and beat times of a sound, found by aubio's beat tracker (aubio_tempo: spectral-flux
// onsets, autocorrelation of the onset function for the period, then Davies & Plumbley's
// context-dependent tracking). We feed it and post-process only.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/util/progress.h"

namespace chaoreo {

struct BeatTrackingSettings {
  int windowSize = 1024;  // FFT size of the onset detection, samples
  int hopSize = 256;      // samples between onset-function values (5.8 ms at 44.1 kHz)
  // aubio keeps predicting beats through silence (an intro, the end of a song); a beat whose
  // +-100 ms holds no sample above this level (dB full scale) is dropped.
  double silenceDb = -60.0;

  std::optional<std::string> validate() const;
};

struct BeatAnalysis {
  double durationSeconds = 0.0;
  double tempoBpm = 0.0;          // 60 / median inter-beat interval; 0 with fewer than 2 beats
  double aubioTempoBpm = 0.0;     // aubio's own estimate at the end of the sound
  double confidence = 0.0;        // aubio's tempo confidence at the end, in [0, 1]
  std::vector<double> beatTimes;  // seconds from the start of the sound, increasing
};

// Runs the tracker over mono samples. Progress stage "beats"; throws Cancelled,
// std::invalid_argument for bad settings or a sample rate below 1000 Hz.
BeatAnalysis trackBeats(std::span<const float> samples, int sampleRate,
                        const BeatTrackingSettings& settings = {}, const Progress& progress = {});

}  // namespace chaoreo
