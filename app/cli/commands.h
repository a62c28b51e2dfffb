#pragma once
// Each chaoreo-cli subcommand lives in its own file and registers itself here.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/audio/decoded_audio.h"
#include "core/motion/skeleton.h"

namespace chaoreo::cli {

void addInfoCommand(CLI::App& app);
void addFkCommand(CLI::App& app);
void addTrainCommand(CLI::App& app);
void addGraphCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addInterpolateCommand(CLI::App& app);
void addEvalInbetweenCommand(CLI::App& app);
void addVaryCommand(CLI::App& app);
void addSmoothCommand(CLI::App& app);
void addBeatsCommand(CLI::App& app);

// The audio file part of `info` (beats_command.cpp): format, rate, channels, duration.
nlohmann::json describeAudioFile(const AudioFileInfo& info);
// By extension: .wav .flac .ogg .mp3 ... (info describes these as sound, not BVH).
bool looksLikeAudioFile(const std::string& path);
// Linked with render/ and Qt Gui only in GUI builds (render_video_command.cpp); elsewhere a
// stub that explains (render_video_unavailable.cpp).
void addRenderVideoCommand(CLI::App& app);

// The --positions option shared by every command that reads BVH: auto|additive|replace.
struct PositionOption {
  std::string value = "auto";
  void addTo(CLI::App& command);
  std::optional<PositionConvention> convention() const;
};

}  // namespace chaoreo::cli
