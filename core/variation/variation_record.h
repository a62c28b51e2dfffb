#pragma once
// A variation as it is kept beside its BVH (OUT.bvh.variation.json, docs/chaos.md): where its
// postures came from, the parameters that made it, the source frame of every output frame and
// the abrupt transitions. `smooth` reads it to know which seams to fill; the same parameters
// regenerate the same order bit for bit.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/variation/abrupt_transition.h"
#include "core/variation/variation.h"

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
  // FNV-1a 64 (core/util/checksum.h) of the source BVH's bytes and of the variation's own BVH,
  // so that a source overwritten since, or a BVH and sidecar from two different runs of
  // `vary`, are reported instead of smoothed silently. Absent in sidecars written before.
  std::optional<std::uint64_t> sourceChecksum;
  std::optional<std::uint64_t> bvhChecksum;
};

inline constexpr const char* kVariationFormat = "chaoreo-variation";
inline constexpr int kVariationFormatVersion = 1;
// JSON nesting a sidecar may have (the format needs 3).
inline constexpr int kMaxVariationJsonDepth = 16;

// The sidecar path of a variation written to `bvhPath`: "<bvhPath>.variation.json".
std::filesystem::path variationSidecarPath(const std::filesystem::path& bvhPath);

nlohmann::json variationToJson(const VariationRecord& record);
// Throws std::invalid_argument naming the first missing or inconsistent field.
VariationRecord variationFromJson(const nlohmann::json& json);

// Written atomically. Throws FileError.
void saveVariationRecord(const std::filesystem::path& path, const VariationRecord& record);

// Writes the variation's BVH text and its sidecar as one set (atomic_file_set.h) under the
// BVH's lock, the sidecar last, recording the BVH's checksum in it. Throws FileError.
void saveVariationWithBvh(const std::filesystem::path& bvhPath, std::string_view bvhText,
                          VariationRecord record);

// A problem when the files around `record` are not the ones it was made with: the source at
// record.sourcePath changed (checksum), or the BVH at `bvhPath` is not the one written with
// this sidecar. nullopt when they match or the sidecar has no checksums.
std::optional<std::string> variationFilesMismatch(const VariationRecord& record,
                                                  const std::filesystem::path& bvhPath);
// The sidecar's text; FileError names `fileName` (the fuzz target's entry point).
VariationRecord parseVariationRecord(std::string_view text, const std::string& fileName);
// Throws FileError(path, line, problem) for unreadable, malformed or inconsistent files.
VariationRecord loadVariationRecord(const std::filesystem::path& path);

}  // namespace chaoreo
