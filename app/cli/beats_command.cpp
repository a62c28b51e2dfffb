// chaoreo-cli beats AUDIO [--json]: tempo and beat times of a sound file (docs/music.md), and
// the audio part of `info`.

#include <fmt/format.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "core/audio/audio_decoder.h"
#include "core/audio/beat_tracking.h"

namespace chaoreo::cli {

namespace {

struct BeatsArgs {
  std::string file;
  BeatTrackingSettings settings;
  bool json = false;
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void run(const BeatsArgs& args) {
  if (auto problem = args.settings.validate())
    throw UsageError(*problem);  // a value outside its range: exit 2
  auto t0 = std::chrono::steady_clock::now();
  const DecodedAudio audio = decodeAudioFile(args.file);
  const double decodeMs = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  const BeatAnalysis beats = trackBeats(audio.samples, audio.sampleRate, args.settings);
  const double beatsMs = msSince(t0);

  if (args.json) {
    nlohmann::json out = describeAudioFile(audio.info);
    out["duration"] = audio.durationSeconds();
    out["tempo_bpm"] = beats.tempoBpm;
    out["aubio_tempo_bpm"] = beats.aubioTempoBpm;
    out["confidence"] = beats.confidence;
    out["beat_count"] = beats.beatTimes.size();
    out["beats"] = beats.beatTimes;
    out["decode_ms"] = decodeMs;
    out["beats_ms"] = beatsMs;
    std::cout << out.dump(2) << "\n";
    return;
  }
  fmt::print("{}: {:.3f} s, {} Hz, {} channel(s), {}\n", args.file, audio.durationSeconds(),
             audio.sampleRate, audio.info.channels, audio.info.format);
  fmt::print("tempo {:.2f} bpm (aubio {:.2f}), confidence {:.2f}, {} beats\n", beats.tempoBpm,
             beats.aubioTempoBpm, beats.confidence, beats.beatTimes.size());
  std::string line;
  for (std::size_t i = 0; i < beats.beatTimes.size(); ++i) {
    line += fmt::format("{:9.3f}", beats.beatTimes[i]);
    if (i % 8 == 7 || i + 1 == beats.beatTimes.size()) {
      fmt::print("{}\n", line);
      line.clear();
    }
  }
  fmt::print("decoded in {:.0f} ms, beats in {:.0f} ms\n", decodeMs, beatsMs);
}

}  // namespace

nlohmann::json describeAudioFile(const AudioFileInfo& info) {
  return {{"path", info.path},
          {"kind", "audio"},
          {"format", info.format},
          {"encoding", info.encoding},
          {"sample_rate", info.sampleRate},
          {"channels", info.channels},
          {"frames", info.frames},
          {"duration", info.durationSeconds()}};
}

bool looksLikeAudioFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* audio :
       {".wav", ".wave", ".flac", ".ogg", ".oga", ".opus", ".mp3", ".aif", ".aiff", ".caf", ".w64"})
    if (ext == audio) return true;
  return false;
}

void addBeatsCommand(CLI::App& app) {
  auto args = std::make_shared<BeatsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "beats", "Tempo and beat times of a sound file (WAV, FLAC, Ogg, MP3), found with aubio");
  cmd->add_option("file", args->file, "Sound file")->required();
  cmd->add_option("--window", args->settings.windowSize, "Onset FFT size in samples")
      ->capture_default_str();
  cmd->add_option("--hop", args->settings.hopSize, "Samples between onset values")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
