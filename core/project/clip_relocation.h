#pragma once
// A project whose clips moved: which clip files are missing, and pointing them at their new
// place. When the dancer locates one missing clip, the others that sat in the same folder are
// looked for in the new folder too (a moved folder is the usual reason).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/motion.h"
#include "core/project/project.h"

namespace chaoreo {

struct MissingClip {
  int clip = 0;                // index into Project::clips
  std::filesystem::path path;  // where the project expected it
};

// Clips whose file does not exist (or is not a regular file), in project order.
std::vector<MissingClip> missingClips(const Project& project);

// Points clip `clip` at `newPath`, then, for every other missing clip that lived in the same
// folder as the old path, uses "<new folder>/<its file name>" if that file exists. Returns the
// indices of every clip relocated (the first being `clip`). Throws std::out_of_range for a bad
// index and std::invalid_argument if `newPath` is not an existing regular file.
std::vector<int> relocateClip(Project& project, int clip, const std::filesystem::path& newPath);

// Whether `loaded` can stand for the project's clip: same joint and frame counts as recorded
// when it was added (0 = not recorded). A sentence naming the difference, or nullopt.
std::optional<std::string> relocatedClipMismatch(const ProjectClip& expected, const Clip& loaded);

}  // namespace chaoreo
