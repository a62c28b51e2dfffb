#pragma once
// The project file (docs/project-format.md): one JSON document
//   {"format": "chaoreo-project", "version": 1, "clips": [...], "model": {...}, ...}
// Paths are stored twice, relative to the project's folder and absolute; on load the relative
// one wins when it exists, so a project folder moved together with its clips still opens.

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
inline constexpr std::string_view kProjectFileExtension = ".chaoreo";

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

// Text forms of the two (pretty-printed JSON, one trailing newline). parseProject reports bad
// JSON (corrupt or truncated) as FileError(fileName, line, problem).
std::string formatProject(const Project& project, const std::filesystem::path& baseDir);
Project parseProject(std::string_view text, const std::filesystem::path& baseDir,
                     const std::string& fileName);

// Writes atomically (temporary file + fsync + rename, core/io/text_file.h): after a crash at
// any moment the file on disk is the old project or the new one. Throws FileError (also for
// an invalid project, leaving the file untouched).
void saveProject(const std::filesystem::path& path, const Project& project);

// Saves a project together with the model file it owns (project.model.path, the text of
// formatGrammarModel) as one set (core/io/atomic_file_set.h) under the project's lock: the
// model first, the project last, so a failure at any point leaves the old project and its old
// model whole. An empty `modelText` is saveProject. Throws FileError.
void saveProjectWithModel(const std::filesystem::path& path, const Project& project,
                          std::string_view modelText);

// Reads, parses and validates. Throws FileError; never returns a half-read project, so a
// caller that keeps its current project on error changes nothing.
Project loadProject(const std::filesystem::path& path);

// Deletes the temporary files ("<path>.tmp-<pid>") that saves of `path` killed mid-write left
// behind, skipping those whose process is still alive (it may be saving now). Returns how
// many were removed. Never throws.
int removeStaleSaveTemporaries(const std::filesystem::path& path);

}  // namespace chaoreo
