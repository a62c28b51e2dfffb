// chaoreo-cli info FILE... [--json]: what a BVH file holds.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/audio/audio_decoder.h"
#include "core/io/bvh_import.h"
#include "core/io/bvh_reader.h"
#include "core/io/file_error.h"

namespace chaoreo::cli {

namespace {

struct InfoArgs {
  std::vector<std::string> files;
  bool json = false;
  PositionOption positions;
};

nlohmann::json describe(const std::string& path, const BvhDocument& doc,
                        const PositionConventionGuess& guess, PositionConvention used) {
  const Skeleton& s = doc.skeleton;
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
          {"joint_list", joints},
          {"warnings", doc.warnings}};
}

void printHuman(const nlohmann::json& info) {
  fmt::print("{}\n", info["path"].get<std::string>());
  fmt::print("  joints {}, end sites {}, channels {}\n", info["joints"].get<int>(),
             info["end_sites"].get<int>(), info["channels"].get<int>());
  fmt::print("  frames {}, frame time {:.7g} s ({:.4g} fps), duration {:.3f} s\n",
             info["frames"].get<int>(), info["frame_time"].get<double>(), info["fps"].get<double>(),
             info["duration"].get<double>());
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
      const BvhDocument doc = readBvhDocument(path);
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
                                     "files; format, rate, channels and duration of sound files");
  cmd->add_option("files", args->files, "BVH or sound files")->required();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  args->positions.addTo(*cmd);
  cmd->callback([args] {
    if (const int rc = run(*args); rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace chaoreo::cli
