// chaoreo-cli info FILE... [--json]: what a BVH file holds; the clip of a glTF/GLB, FBX or DAE
// (read through Assimp, as export reads it); a sound file's format.

#include <fmt/format.h>

#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/audio/audio_decoder.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/clip_loader.h"
#include "core/io/file_error.h"

namespace chaoreo::cli {

namespace {

struct InfoArgs {
  std::vector<std::string> files;
  bool json = false;
  PositionOption positions;
};

// Every joint as `info --json` lists it, whatever format the clip came from.
nlohmann::json describeJoints(const Skeleton& s) {
  nlohmann::json joints = nlohmann::json::array();
  for (const Joint& j : s.joints) {
    nlohmann::json channels = nlohmann::json::array();
    for (Channel c : j.channels) channels.push_back(channelName(c));
    joints.push_back(
        {{"name", j.name},
         {"parent", j.parent < 0 ? nlohmann::json() : nlohmann::json(s.joints[j.parent].name)},
         {"offset", {j.offset.x(), j.offset.y(), j.offset.z()}},
         {"channels", channels},
         {"rotation_order", rotationOrderName(j.channels)}});
  }
  return joints;
}

nlohmann::json describe(const std::string& path, const BvhDocument& doc,
                        const PositionConventionGuess& guess, PositionConvention used) {
  const Skeleton& s = doc.skeleton;
  return {{"path", path},
          {"joints", s.jointCount()},
          {"end_sites", s.endSites.size()},
          {"frames", doc.frameCount},
          {"frame_time", doc.frameTime},
          {"fps", 1.0 / doc.frameTime},
          {"duration", doc.frameCount * doc.frameTime},
          {"channels", s.channelCount()},
          {"position_convention", positionConventionName(used)},
          {"position_convention_detected", positionConventionName(guess.convention)},
          {"conventions_agree", guess.conventionsAgree},
          {"position_convention_reason", guess.reason},
          {"joint_list", describeJoints(s)},
          {"warnings", doc.warnings}};
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool isRegularFile(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string importedFormatName(const std::string& ext) {
  if (ext == ".gltf") return "glTF";
  if (ext == ".glb") return "GLB";
  if (ext == ".fbx") return "FBX";
  return "COLLADA";
}

// An imported clip as Chaoreo holds it (what export would write from it): the skeleton and
// motion Assimp gave, sampled at the rate its keys give. No position-channel convention (that
// is a BVH question).
nlohmann::json describe(const std::string& path, const Clip& clip, const std::string& format) {
  const Skeleton& s = clip.skeleton;
  const Motion& m = clip.motion;
  return {{"path", path},
          {"format", format},
          {"joints", s.jointCount()},
          {"end_sites", s.endSites.size()},
          {"frames", m.frameCount()},
          {"frame_time", m.frameTime()},
          {"fps", 1.0 / m.frameTime()},
          {"duration", m.duration()},
          {"channels", s.channelCount()},
          {"joint_list", describeJoints(s)},
          {"warnings", clip.warnings}};
}

void printHuman(const nlohmann::json& info) {
  fmt::print("{}\n", info["path"].get<std::string>());
  if (info.contains("format"))
    fmt::print("  {}, read through Assimp\n", info["format"].get<std::string>());
  fmt::print("  joints {}, end sites {}, channels {}\n", info["joints"].get<int>(),
             info["end_sites"].get<int>(), info["channels"].get<int>());
  fmt::print("  frames {}, frame time {:.7g} s ({:.4g} fps), duration {:.3f} s\n",
             info["frames"].get<int>(), info["frame_time"].get<double>(), info["fps"].get<double>(),
             info["duration"].get<double>());
  if (info.contains("position_convention"))
    fmt::print("  position channels: {} ({})\n", info["position_convention"].get<std::string>(),
               info["position_convention_reason"].get<std::string>());
  std::map<std::string, int> orders;
  for (const auto& j : info["joint_list"]) orders[j["rotation_order"].get<std::string>()]++;
  fmt::print("  rotation orders:");
  for (const auto& [order, n] : orders) fmt::print(" {} x{}", order.empty() ? "(none)" : order, n);
  fmt::print("\n");
  for (const auto& j : info["joint_list"]) {
    std::string channels;
    for (const auto& c : j["channels"]) channels += " " + c.get<std::string>();
    fmt::print("    {:<28} {}{}\n", j["name"].get<std::string>(), j["channels"].size(), channels);
  }
  for (const auto& w : info["warnings"]) fmt::print("  warning: {}\n", w.get<std::string>());
}

int run(const InfoArgs& args) {
  nlohmann::json all = nlohmann::json::array();
  int failures = 0;
  for (const std::string& path : args.files) {
    try {
      if (looksLikeAudioFile(path)) {
        const nlohmann::json info = describeAudioFile(probeAudioFile(path));
        if (args.json)
          all.push_back(info);
        else
          fmt::print("{}\n  sound: {}, {}, {} Hz, {} channel(s), duration {:.3f} s\n", path,
                     info["format"].get<std::string>(), info["encoding"].get<std::string>(),
                     info["sample_rate"].get<int>(), info["channels"].get<int>(),
                     info["duration"].get<double>());
        continue;
      }
      if (const std::string ext = lowerExtension(path); ext != ".bvh" && isLoadableClip(path)) {
        const Clip clip = loadClip(path);
        nlohmann::json info = describe(path, clip, importedFormatName(ext));
        for (const auto& w : clip.warnings) std::cerr << "warning: " << w << "\n";
        if (args.json)
          all.push_back(std::move(info));
        else
          printHuman(info);
        continue;
      }
      // A file cut inside a frame is described by its complete frames, with a warning.
      const BvhDocument doc = readBvhDocument(path, {.keepCompleteFrames = true});
      const PositionConventionGuess guess = detectPositionConvention(doc);
      const PositionConvention used = args.positions.convention().value_or(guess.convention);
      nlohmann::json info = describe(path, doc, guess, used);
      for (const auto& w : doc.warnings) std::cerr << "warning: " << w << "\n";
      if (args.json)
        all.push_back(std::move(info));
      else
        printHuman(info);
    } catch (const FileError& e) {
      std::cerr << "chaoreo-cli info: " << e.what() << "\n";
      // A file of another kind read as BVH: say what info reads rather than only what the
      // BVH parser expected.
      if (const std::string ext = lowerExtension(path);
          ext != ".bvh" && !isLoadableClip(path) && isRegularFile(path))
        std::cerr << "chaoreo-cli info: " << path
                  << " was read as BVH; info reads BVH files, .gltf/.glb/.fbx/.dae clips and "
                     "sound files (.wav .flac .ogg .mp3 ...)\n";
      ++failures;
    }
  }
  if (args.json) std::cout << nlohmann::json{{"files", all}}.dump(2) << "\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info",
                                     "Joints, frames, frame time, channels and warnings of BVH "
                                     "files and glTF/GLB, FBX, DAE clips; format, rate, channels "
                                     "and duration of sound files");
  cmd->add_option("files", args->files, "BVH, glTF/GLB, FBX, DAE or sound files")->required();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  args->positions.addTo(*cmd);
  cmd->callback([args] {
    if (const int rc = run(*args); rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace chaoreo::cli
