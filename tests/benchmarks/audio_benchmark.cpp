// Audio figures (README "Music"): the waveform summary of a 5-minute sound (the Done-when:
// ready <= 300 ms after decoding), a timeline-wide envelope query, decoding a 5-minute WAV,
// and aubio's beat tracking over it. Run: build/ci/tests/benchmarks/bench_audio

#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/audio/audio_decoder.h"
#include "core/audio/beat_tracking.h"
#include "core/audio/waveform_summary.h"
#include "tests/support/sound_files.h"
#include "tests/support/synthetic_music.h"

namespace chaoreo {
namespace {

// Five minutes of a 124 bpm drum track at 44.1 kHz (made once).
const test::SynthTrack& fiveMinutes() {
  static const test::SynthTrack track = test::synthesizeTrack(
      {.name = "5 min", .style = test::SynthStyle::Drums, .bpm = 124.0, .seconds = 300.0});
  return track;
}

void BM_WaveformSummaryFiveMinutes(benchmark::State& state) {
  const auto& t = fiveMinutes();
  for (auto _ : state) {
    WaveformSummary w = WaveformSummary::build(t.samples, t.spec.sampleRate);
    benchmark::DoNotOptimize(w);
  }
  state.counters["samples"] = static_cast<double>(t.samples.size());
}
BENCHMARK(BM_WaveformSummaryFiveMinutes)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// One repaint of a 1920-pixel timeline showing the whole sound, and a 10 s window.
void BM_WaveformEnvelope1920(benchmark::State& state) {
  const auto& t = fiveMinutes();
  const WaveformSummary w = WaveformSummary::build(t.samples, t.spec.sampleRate);
  const double span = static_cast<double>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(w.envelope(100.0, 100.0 + span, 1920));
}
BENCHMARK(BM_WaveformEnvelope1920)->Arg(10)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_DecodeFiveMinuteWav(benchmark::State& state) {
  const auto& t = fiveMinutes();
  const auto dir = test::scratchFolder("bench");
  const auto path = test::writeSoundFile(dir / "five.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16,
                                         t.spec.sampleRate, 1, t.samples);
  for (auto _ : state) benchmark::DoNotOptimize(decodeAudioFile(path));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_DecodeFiveMinuteWav)->Unit(benchmark::kMillisecond);

void BM_TrackBeatsFiveMinutes(benchmark::State& state) {
  const auto& t = fiveMinutes();
  for (auto _ : state) benchmark::DoNotOptimize(trackBeats(t.samples, t.spec.sampleRate));
}
BENCHMARK(BM_TrackBeatsFiveMinutes)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace chaoreo

BENCHMARK_MAIN();
