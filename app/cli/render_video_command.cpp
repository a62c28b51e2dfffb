// chaoreo-cli render-video PROJECT|CLIP -o OUT.mp4 [--size WxH] [--fps F] [--range A:B]
//   [--quality CRF] [--preset P] [--audio FILE] [--audio-start S] [--variation N] [--fixed-camera]
//   [--onion N] [--no-trail] [--force] [--json]
// A playblast (render/playblast.h): the editor's 3D view of the clip rendered offscreen and
// encoded to H.264 in MP4. The one command that needs OpenGL: it starts a QGuiApplication
// (an X display; xvfb-run without one), and is only built with CHAOREO_BUILD_GUI.

#include <fmt/format.h>

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <charconv>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "core/io/clip_loader.h"
#include "core/io/file_error.h"
#include "core/project/project_file.h"
#include "core/variation/variation_generation.h"
#include "render/clip_extent.h"
#include "render/playblast.h"

namespace chaoreo::cli {
namespace {

struct RenderVideoArgs {
  std::string input;
  std::string output;
  std::string size = "1280x720";
  double fps = 30.0;
  std::string range;
  int quality = 20;
  std::string preset = "veryfast";
  std::string audio;
  double audioStart = 0.0;
  std::optional<int> variation;
  bool fixedCamera = false;
  int onion = 0;
  bool noTrail = false;
  bool noAudio = false;
  bool force = false;
  bool json = false;
  PositionOption positions;
};

int parseNumber(std::string_view text, std::string_view what, std::string_view whole) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw std::invalid_argument(fmt::format("{} '{}': '{}' is not a number", what, whole, text));
  }
  return value;
}

// "A:B": frames A..B of the clip, both included; "A:" to the end, ":B" from 0.
std::pair<int, int> parseRange(const std::string& text, int frames) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    throw std::invalid_argument(
        fmt::format("--range '{}' must look like A:B (first and last frame)", text));
  }
  const std::string_view view(text);
  const int first = colon == 0 ? 0 : parseNumber(view.substr(0, colon), "--range", text);
  const int last =
      colon + 1 == text.size() ? frames - 1 : parseNumber(view.substr(colon + 1), "--range", text);
  return {first, last};
}

std::pair<int, int> parseSize(const std::string& text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
    throw std::invalid_argument(fmt::format("--size '{}' must look like 1280x720", text));
  return {parseNumber(std::string_view(text).substr(0, x), "--size", text),
          parseNumber(std::string_view(text).substr(x + 1), "--size", text)};
}

// A project's clip as the editor plays it: at its corrected capture rate, if it has one.
Clip loadProjectClip(const ProjectClip& saved) {
  Clip clip = loadClip(saved.path);
  if (saved.captureFps > 0.0) clip.motion.setFrameTime(1.0 / saved.captureFps);
  return clip;
}

// The clip to show: a motion file as it is, or a project's active clip (or a variation).
// A project's sound track (docs/music.md) comes with it unless --audio names another, and a
// project clip's dancer colour (a variation is drawn in the default, as in the editor).
Clip loadShownClip(const RenderVideoArgs& args, std::string& shownName,
                   std::optional<ProjectSoundTrack>& sound, ProjectDancer& dancer) {
  const std::filesystem::path input(args.input);
  if (input.extension() != ".chaoreo") {
    if (args.variation) throw std::invalid_argument("--variation needs a project (.chaoreo)");
    Clip clip = loadClip(input, {.positionConvention = args.positions.convention(),
                                 .framesPerSecond = std::nullopt});
    shownName = clip.name;
    return clip;
  }
  const Project project = loadProject(input);
  sound = project.soundTrack;
  if (args.variation) {
    const int v = *args.variation;
    if (v < 0 || v >= static_cast<int>(project.variations.size())) {
      throw std::invalid_argument(fmt::format("{}: --variation {} is not one of its {} variations",
                                              args.input, v, project.variations.size()));
    }
    const ProjectVariation& variation = project.variations[static_cast<std::size_t>(v)];
    const ProjectClip& source = project.clips.at(static_cast<std::size_t>(variation.sourceClip));
    shownName = variation.name;
    return playVariation(loadProjectClip(source), variation);
  }
  if (project.clips.empty()) throw std::invalid_argument(args.input + ": the project has no clips");
  const int active = project.view.activeClip >= 0 &&
                             project.view.activeClip < static_cast<int>(project.clips.size())
                         ? project.view.activeClip
                         : 0;
  const ProjectClip& shown = project.clips[static_cast<std::size_t>(active)];
  shownName = shown.name;
  dancer = shown.dancer;
  return loadProjectClip(shown);
}

// A file the command reads: missing or a folder is bad input (exit 1, docs/cli.md), said by
// us rather than by CLI11's ExistingFile (exit 2).
void requireRegularFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return;
  throw FileError(path, 0,
                  std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
}

int run(const RenderVideoArgs& args) {
  // Before Qt starts (which needs a display): what the files and the output allow.
  requireRegularFile(args.input);
  if (!args.audio.empty()) requireRegularFile(args.audio);
  std::vector<std::filesystem::path> inputs{args.input};
  if (!args.audio.empty()) inputs.emplace_back(args.audio);
  refuseOverwritingInputs({args.output}, inputs, args.force);

  // OpenGL through Qt needs a QGuiApplication; made here so other commands never start Qt.
  int argc = 1;
  char name[] = "chaoreo-cli";
  char* argv[] = {name, nullptr};
  QGuiApplication app(argc, argv);

  std::string shownName;
  std::optional<ProjectSoundTrack> sound;
  ProjectDancer dancer;
  const Clip clip = loadShownClip(args, shownName, sound, dancer);
  const ClipExtent extent = measureClipExtent(clip);
  PlayblastJob job;
  job.clips.push_back({&clip, &extent});
  if (const auto rgb = dancerRgb(dancer.color)) job.clips.back().color = glm::vec3((*rgb)[0], (*rgb)[1], (*rgb)[2]);
  if (!args.range.empty()) {
    std::tie(job.firstFrame, job.lastFrame) = parseRange(args.range, clip.motion.frameCount());
  }
  std::tie(job.video.width, job.video.height) = parseSize(args.size);
  job.video.fps = args.fps;
  job.video.crf = args.quality;
  job.video.preset = args.preset;
  job.video.audioFile = args.audio;
  job.video.audioStartSeconds = args.audioStart;
  std::string soundNote = args.audio.empty() ? "" : ", sound " + args.audio;
  if (args.audio.empty() && sound && !args.noAudio) {
    // The project's music: its offset is the sound time at frame 0.
    job.video.audioFile = sound->path;
    const double frameTime = clip.motion.frameTime() > 0.0 ? clip.motion.frameTime() : 1.0 / 30.0;
    job.video.audioStartSeconds = sound->offsetSeconds + job.firstFrame * frameTime;
    soundNote = ", the project's sound track " + sound->path.filename().string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(sound->path, ec)) {
      throw std::invalid_argument(
          fmt::format("{}: the project's sound track {} is missing (relocate it in the editor, or "
                      "--no-audio)",
                      args.input, sound->path.string()));
    }
    refuseOverwritingInputs({args.output}, {sound->path}, args.force);
  }
  if (args.noAudio) job.video.audioFile.clear();
  job.look.onionSkins = args.onion > 0;
  if (args.onion > 0) job.look.onionCount = args.onion;
  job.look.showTrail = !args.noTrail;
  job.followDancer = !args.fixedCamera;
  job.output = args.output;
  if (const std::string problem = job.validate(); !problem.empty()) {
    throw std::invalid_argument(fmt::format("{}: {}", args.output, problem));
  }

  const auto start = std::chrono::steady_clock::now();
  PlayblastRun playblast(job);
  while (playblast.step()) {
  }
  const auto rendered = std::chrono::steady_clock::now();
  playblast.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double videoSeconds = playblast.frameCount() / job.video.fps;
  const int lastFrame = job.lastFrame < 0 ? clip.motion.frameCount() - 1 : job.lastFrame;
  if (!args.json) {
    fmt::print("wrote {}\n", args.output);
    fmt::print(
        "{}: frames {}:{} of {}, {} video frames {}x{} at {:.6g} fps ({:.3f} s), H.264 (libx264 "
        "{}, crf {}){}\n",
        shownName, job.firstFrame, lastFrame, clip.name, playblast.frameCount(), job.video.width,
        job.video.height, job.video.fps, videoSeconds, job.video.preset, job.video.crf,
        args.audio.empty() ? "" : ", sound " + args.audio);
    fmt::print("took {:.2f} s ({:.2f}x real time; drawing done after {:.2f} s) on {}\n", seconds,
               seconds / videoSeconds, std::chrono::duration<double>(rendered - start).count(),
               playblast.rendererName().toStdString());
    return 0;
  }
  std::cout << nlohmann::json{{"input", args.input},
                              {"output", args.output},
                              {"shown", shownName},
                              {"first_frame", job.firstFrame},
                              {"last_frame", lastFrame},
                              {"frames", playblast.frameCount()},
                              {"width", job.video.width},
                              {"height", job.video.height},
                              {"fps", job.video.fps},
                              {"duration_s", videoSeconds},
                              {"seconds", seconds},
                              {"real_time_factor", seconds / videoSeconds},
                              {"renderer", playblast.rendererName().toStdString()},
                              {"sound", job.video.audioFile.string()}}
                   .dump(2)
            << "\n";
  return 0;
}

}  // namespace

void addRenderVideoCommand(CLI::App& app) {
  auto args = std::make_shared<RenderVideoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render-video", "Render the 3D view of a clip or project to an MP4 video (H.264)");
  cmd->add_option("input", args->input,
                  "A clip (.bvh, .gltf, .glb, .fbx, .dae) or a project (.chaoreo)")
      ->required();
  cmd->add_option("-o,--output", args->output, "The .mp4 to write")->required();
  cmd->add_option("--size", args->size, "Video size WxH (even numbers)")->capture_default_str();
  cmd->add_option("--fps", args->fps, "Video frame rate")->capture_default_str();
  cmd->add_option("--range", args->range,
                  "Frames A:B of the clip, 0-based, both included (A: or :B)");
  cmd->add_option("--quality", args->quality, "x264 CRF: 0 lossless .. 51 worst")
      ->capture_default_str();
  cmd->add_option("--preset", args->preset, "x264 speed preset")
      ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                             "slow", "slower", "veryslow"}))
      ->capture_default_str();
  cmd->add_option("--audio", args->audio, "A sound file to mux in (AAC), cut to the video");
  cmd->add_option("--audio-start", args->audioStart,
                  "Seconds into the sound file that play with the first frame");
  cmd->add_flag("--no-audio", args->noAudio, "Leave out the project's sound track");
  cmd->add_option("--variation", args->variation, "Project: render this variation (0-based)");
  cmd->add_flag("--fixed-camera", args->fixedCamera, "Do not follow the dancer across the floor");
  // 30 as in the editor's inspector: each ghost is a whole posture drawn every frame (a
  // count of 2^31 looped for minutes per frame).
  cmd->add_option("--onion", args->onion, "Onion skins on each side (0: none)")
      ->check(CLI::Range(0, 30))
      ->capture_default_str();
  cmd->add_flag("--no-trail", args->noTrail, "Leave out the root's floor trail");
  cmd->add_flag("--force", args->force, "Write the output even when it is one of the inputs");
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  args->positions.addTo(*cmd);
  cmd->callback([args] {
    if (const int status = run(*args); status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace chaoreo::cli
