#pragma once
// Autosave and crash recovery. The editor writes the session every few minutes to an autosave
// file (atomically, like a save):
//   - a project that has a file:  "<folder>/.<name>.autosave" beside it, falling back to the
//     per-user folder when that folder is not writable;
//   - an untitled session:        "<per-user folder>/untitled-<pid>.chaoreo.autosave".
// The per-user folder is $XDG_STATE_HOME/chaoreo/autosave (default ~/.local/state/...).
// A clean save or close deletes the autosave. At start-up (or when opening a project) an
// autosave that is newer than its project — or whose project no longer exists — and that
// loads is offered for recovery. The autosave records the project path it belongs to, so a
// per-user autosave still knows where to save back.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/project/project.h"

namespace chaoreo {

// $XDG_STATE_HOME/chaoreo/autosave, or $HOME/.local/state/chaoreo/autosave. Not created.
std::filesystem::path perUserAutosaveFolder();

// "<folder>/.<name>.autosave" for a project file.
std::filesystem::path autosavePathBeside(const std::filesystem::path& projectPath);
// Where this process autosaves an untitled session.
std::filesystem::path untitledAutosavePath();

// Writes `project` as the autosave of `projectPath` (empty: untitled) and returns the file it
// wrote. Creates the per-user folder when needed. Throws FileError.
std::filesystem::path writeAutosave(const Project& project,
                                    const std::filesystem::path& projectPath);

// Deletes every autosave of `projectPath` (empty: this process's untitled one). Never throws.
void discardAutosave(const std::filesystem::path& projectPath);

struct RecoveryCandidate {
  std::filesystem::path autosavePath;
  std::filesystem::path projectPath;  // the project it belongs to; empty for an untitled one
  Project project;                    // already loaded and validated
  std::string reason;                 // "newer than the project", "the project file is gone"...
};

// The autosave of `projectPath` if it is newer than the project (or the project is missing)
// and loads cleanly. A corrupt autosave is not offered (and not deleted).
std::optional<RecoveryCandidate> findRecovery(const std::filesystem::path& projectPath);

// Autosaves in the per-user folder left by editors that are no longer running (untitled
// sessions, or projects whose own folder was read-only), newest first.
std::vector<RecoveryCandidate> findOrphanedAutosaves();

// Reads an autosave file: the project and the project path it belongs to. Throws FileError.
RecoveryCandidate readAutosave(const std::filesystem::path& autosavePath);

}  // namespace chaoreo
