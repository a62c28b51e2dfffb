#pragma once
// The project document (docs/project-format.md): one JSON object
//   {"format": "chaoreo-project", "version": 1, "clips": [...], "model": {...}, ...}
// and the limits its readers apply. Paths are stored twice, relative to the project's folder
// and absolute; on load the relative one wins when it exists, so a project folder moved
// together with its clips still opens. The file on disk (text, atomic saves) is
// project_file.h; the autosave reads the same document (autosave.h).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/io/json_document.h"
#include "core/project/project.h"

namespace chaoreo {

inline constexpr int kProjectFormatVersion = 1;
inline constexpr std::string_view kProjectFormatName = "chaoreo-project";

// Limits a project file must respect (docs/limits.md), checked before the project is built.
inline constexpr std::uintmax_t kMaxProjectBytes = std::uintmax_t{256} << 20;  // 256 MiB
inline constexpr int kMaxProjectJsonDepth = 64;  // the schema needs 6; the rest is "editor"
inline constexpr std::size_t kMaxProjectClips = 10'000;
inline constexpr std::size_t kMaxProjectVariations = 10'000;
inline constexpr std::size_t kMaxProjectEdits = 1'000'000;
inline constexpr std::size_t kMaxVariationFrames = 10'000'000;  // order entries, as kMaxBvhFrames
inline constexpr std::size_t kMaxFillJoints = 10'000;           // as kMaxBvhJoints
// One hour of music at 1000 bpm.
inline constexpr std::size_t kMaxSoundTrackBeats = 60'000;

// The limits every reader of a project document applies (the project and its autosave).
inline JsonLimits projectJsonLimits() {
  return {.maxBytes = kMaxProjectBytes, .maxDepth = kMaxProjectJsonDepth};
}

// The document, paths made relative to `baseDir` where possible (absolute copies kept too).
// Throws std::invalid_argument when project.validate() fails.
nlohmann::json projectToJson(const Project& project, const std::filesystem::path& baseDir);

// The inverse; relative paths are resolved against `baseDir`. Throws FileError(fileName, 0,
// problem) naming the field, for a wrong format name, a newer or unknown version, a missing
// or mistyped field, a non-unit quaternion, or an inconsistent project (validate()).
Project projectFromJson(const nlohmann::json& document, const std::filesystem::path& baseDir,
                        const std::string& fileName);

}  // namespace chaoreo
