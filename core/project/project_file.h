#pragma once
// The project file on disk (docs/project-format.md): the project document of project_json.h
// as pretty-printed text, saved atomically (alone or with the model it owns) and read back
// within the document's limits.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/project/project.h"
#include "core/project/project_json.h"

namespace chaoreo {

inline constexpr std::string_view kProjectFileExtension = ".chaoreo";

// The document as text (pretty-printed JSON, one trailing newline) and back. parseProject reports
// bad JSON (corrupt or truncated) as FileError(fileName, line, problem).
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
