// chaoreo-cli fk FILE --frame N [--json]: world positions of every joint and end site.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "core/io/bvh_import.h"
#include "core/motion/forward_kinematics.h"

namespace chaoreo::cli {

namespace {

struct FkArgs {
  std::string file;
  int frame = 0;
  bool json = false;
  PositionOption positions;
};

void run(const FkArgs& args) {
  requireBvhInput(args.file, "fk");
  const Clip clip = loadBvh(args.file, {.positionConvention = args.positions.convention()});
  printWarnings(clip);
  const int frames = clip.motion.frameCount();
  if (args.frame < 0 || args.frame >= frames) {
    throw std::runtime_error(fmt::format("{}: frame {} is out of range (the clip has frames 0..{})",
                                         args.file, args.frame, frames - 1));
  }
  const WorldPose pose = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, args.frame));
  const Skeleton& s = clip.skeleton;
  if (!args.json) {
    for (int j = 0; j < s.jointCount(); ++j) {
      const auto& p = pose.jointPositions[j];
      fmt::print("{:<28} {:12.6f} {:12.6f} {:12.6f}\n", s.joints[j].name, p.x(), p.y(), p.z());
    }
    for (std::size_t e = 0; e < s.endSites.size(); ++e) {
      const auto& p = pose.endSitePositions[e];
      fmt::print("{:<28} {:12.6f} {:12.6f} {:12.6f}\n", s.endSiteName(static_cast<int>(e)), p.x(), p.y(), p.z());
    }
    return;
  }
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < s.jointCount(); ++j) {
    const auto& p = pose.jointPositions[j];
    joints.push_back({{"name", s.joints[j].name}, {"position", {p.x(), p.y(), p.z()}}});
  }
  nlohmann::json sites = nlohmann::json::array();
  for (std::size_t e = 0; e < s.endSites.size(); ++e) {
    const auto& p = pose.endSitePositions[e];
    sites.push_back({{"name", s.endSiteName(static_cast<int>(e))},
                     {"joint", s.joints[s.endSites[e].joint].name},
                     {"position", {p.x(), p.y(), p.z()}}});
  }
  std::cout << nlohmann::json{{"file", args.file},
                              {"frame", args.frame},
                              {"frames", frames},
                              {"position_convention", positionConventionName(s.positionConvention)},
                              {"joints", joints},
                              {"end_sites", sites}}
                   .dump(2)
            << "\n";
}

}  // namespace

void addFkCommand(CLI::App& app) {
  auto args = std::make_shared<FkArgs>();
  CLI::App* cmd = app.add_subcommand("fk", "World position of every joint and end site at one frame");
  cmd->add_option("file", args->file, "BVH file")->required();
  cmd->add_option("--frame", args->frame, "Frame index, from 0")->required();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
