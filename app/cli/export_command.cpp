// chaoreo-cli export IN -o OUT.{bvh,gltf,glb} [--range A:B] [--fps F] [--scale S] [--mesh]
//   [--rotation-order ZXY] [--up y|z] [--positions ...] [--json]
// Converts any loadable clip (clip_loader.h) to BVH or glTF 2.0 (core/io/export_clip.h).

#include <fmt/format.h>

#include <charconv>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/cli_checks.h"
#include "app/cli/commands.h"
#include "core/io/clip_loader.h"
#include "core/io/export_clip.h"

namespace chaoreo::cli {

namespace {

struct ExportArgs {
  std::string input;
  std::string output;
  std::string range;
  std::optional<double> fps;
  double scale = 1.0;
  bool mesh = false;
  std::optional<std::string> rotationOrder;
  std::string up = "y";
  bool json = false;
  bool force = false;
  PositionOption positions;
};

int parseFrame(std::string_view text, std::string_view range) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw std::invalid_argument(
        fmt::format("--range '{}': '{}' is not a frame number", range, text));
  }
  return value;
}

// "A:B" means frames A..B, both included; "A:" runs to the end, ":B" starts at 0.
FrameSpan parseRange(const std::string& text, int frames) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    throw std::invalid_argument(
        fmt::format("--range '{}' must look like A:B (first and last frame)", text));
  }
  const std::string_view view(text);
  const std::string_view first = view.substr(0, colon), last = view.substr(colon + 1);
  const int begin = first.empty() ? 0 : parseFrame(first, text);
  const int end = last.empty() ? frames : parseFrame(last, text) + 1;
  return {begin, end};
}

void run(const ExportArgs& args) {
  refuseOverwritingInputs({args.output}, {args.input}, args.force);
  const Clip clip = loadClip(args.input, {.positionConvention = args.positions.convention(),
                                          .framesPerSecond = std::nullopt});
  printWarnings(clip);
  ExportOptions options;
  if (!args.range.empty()) options.range = parseRange(args.range, clip.motion.frameCount());
  options.framesPerSecond = args.fps;
  options.scale = args.scale;
  options.mesh = args.mesh;
  options.rotationOrder = args.rotationOrder;
  options.sourceUp = args.up == "z" ? UpAxis::Z : UpAxis::Y;
  const ExportResult result = exportClip(clip, args.output, options);
  if (!args.json) {
    for (const auto& file : result.files) fmt::print("wrote {}\n", file.string());
    fmt::print("{}: {} joints, {} frames at {:.6g} fps\n", exportFormatName(result.format),
               result.joints, result.frames, result.framesPerSecond);
    return;
  }
  nlohmann::json files = nlohmann::json::array();
  for (const auto& file : result.files) files.push_back(file.string());
  std::cout << nlohmann::json{{"input", args.input},
                              {"format", exportFormatName(result.format)},
                              {"files", files},
                              {"joints", result.joints},
                              {"frames", result.frames},
                              {"fps", result.framesPerSecond},
                              {"warnings", clip.warnings}}
                   .dump(2)
            << "\n";
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd =
      app.add_subcommand("export", "Write a clip as BVH or glTF 2.0 (.gltf + .bin, .glb)");
  cmd->add_option("input", args->input, "Clip to read: .bvh, .gltf, .glb, .fbx, .dae")->required();
  cmd->add_option("-o,--output", args->output, "File to write: .bvh, .gltf or .glb")->required();
  cmd->add_option("--range", args->range,
                  "Frames A:B to export, 0-based, both included (A: or :B)");
  cmd->add_option("--fps", args->fps, "Resample to this frame rate (slerp)");
  cmd->add_option("--scale", args->scale, "Multiply every length (0.01: centimetres to metres)")
      ->capture_default_str();
  cmd->add_flag("--mesh", args->mesh, "glTF: add a capsule per bone, skinned to the skeleton");
  cmd->add_option("--rotation-order", args->rotationOrder,
                  "BVH: rotation channel order for every joint")
      ->check(CLI::IsMember({"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}));
  cmd->add_option("--up", args->up, "Up axis of the input; the output is Y-up")
      ->check(CLI::IsMember({"y", "z"}))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/cli.md)");
  cmd->add_flag("--force", args->force, "Write the output even when it is the input file");
  args->positions.addTo(*cmd);
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
