#pragma once
// A variation as it is kept beside its BVH (OUT.bvh.variation.json, docs/chaos.md): where its
// postures came from, the parameters that made it, the source frame of every output frame and
// the abrupt transitions. `smooth` reads it to know which seams to fill; the same parameters
// regenerate the same order bit for bit.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/chaos/abrupt_transition.h"
#include "core/chaos/variation.h"

namespace chaoreo {

struct VariationRecord {
  std::string sourcePath;  // the source BVH, absolute
  int sourceFrames = 0;
  double frameTime = 1.0 / 30.0;
  VariationSettings settings;
  std::vector<int> order;
  std::vector<AbruptTransition> transitions;
  // null, or the music the cuts were aligned to (vary --audio; docs/music.md), kept verbatim.
  nlohmann::json music;
};

inline constexpr const char* kVariationFormat = "chaoreo-variation";
inline constexpr int kVariationFormatVersion = 1;

// The sidecar path of a variation written to `bvhPath`: "<bvhPath>.variation.json".
std::filesystem::path variationSidecarPath(const std::filesystem::path& bvhPath);

nlohmann::json variationToJson(const VariationRecord& record);
// Throws std::invalid_argument naming the first missing or inconsistent field.
VariationRecord variationFromJson(const nlohmann::json& json);

// Written atomically. Throws FileError.
void saveVariationRecord(const std::filesystem::path& path, const VariationRecord& record);
// Throws FileError(path, line, problem) for unreadable, malformed or inconsistent files.
VariationRecord loadVariationRecord(const std::filesystem::path& path);

}  // namespace chaoreo
