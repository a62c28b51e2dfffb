#pragma once
// Loads a clip from any supported file, chosen by extension: .bvh with Chaoreo's own reader,
// .gltf/.glb/.fbx/.dae through Assimp.

#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

#include "core/motion/motion.h"

namespace chaoreo {

struct ClipLoadOptions {
  std::optional<PositionConvention> positionConvention;  // BVH only; nullopt: detect
  std::optional<double> framesPerSecond;                 // Assimp formats only; nullopt: from keys
  // BVH only: a file cut inside a frame is read as its complete frames, with a warning
  // (BvhReadOptions::keepCompleteFrames), instead of refused as CutMotionError.
  bool keepCompleteFrames = false;
};

// Lower-case extensions with the dot, for file dialogs: ".bvh", ".gltf", ".glb", ".fbx", ".dae".
std::span<const std::string_view> loadableClipExtensions();

// Whether `path`'s extension (case-insensitive) is one of them.
bool isLoadableClip(const std::filesystem::path& path);

// Throws FileError for an unsupported extension and for every read error of the format.
Clip loadClip(const std::filesystem::path& path, const ClipLoadOptions& options = {});

// Whether `clip` holds only the complete frames of a file cut inside a frame (read with
// keepCompleteFrames; its warnings say where, and how many frames were kept of how many).
bool isCutShort(const Clip& clip);

}  // namespace chaoreo
