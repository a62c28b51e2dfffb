#include "core/project/clip_relocation.h"

#include <fmt/format.h>

#include <stdexcept>
#include <system_error>

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

bool isRegularFile(const fs::path& path) {
  std::error_code ec;
  return !path.empty() && fs::is_regular_file(path, ec);
}

}  // namespace

std::vector<MissingClip> missingClips(const Project& project) {
  std::vector<MissingClip> missing;
  for (int i = 0; i < static_cast<int>(project.clips.size()); ++i) {
    if (!isRegularFile(project.clips[i].path)) missing.push_back({i, project.clips[i].path});
  }
  return missing;
}

std::vector<int> relocateClip(Project& project, int clip, const fs::path& newPath) {
  ProjectClip& target = project.clips.at(static_cast<std::size_t>(clip));
  if (!isRegularFile(newPath)) {
    throw std::invalid_argument(newPath.string() + " is not an existing file");
  }
  const fs::path oldFolder = target.path.parent_path();
  const fs::path newFolder = fs::absolute(newPath).lexically_normal().parent_path();
  target.path = fs::absolute(newPath).lexically_normal();
  std::vector<int> relocated = {clip};
  for (int i = 0; i < static_cast<int>(project.clips.size()); ++i) {
    ProjectClip& other = project.clips[i];
    if (i == clip || isRegularFile(other.path) || other.path.parent_path() != oldFolder) continue;
    const fs::path candidate = newFolder / other.path.filename();
    if (isRegularFile(candidate)) {
      other.path = candidate;
      relocated.push_back(i);
    }
  }
  return relocated;
}

std::optional<std::string> relocatedClipMismatch(const ProjectClip& expected, const Clip& loaded) {
  if (expected.jointCount > 0 && expected.jointCount != loaded.skeleton.jointCount()) {
    return fmt::format("{} has {} joints, but clip \"{}\" had {}", loaded.sourcePath,
                       loaded.skeleton.jointCount(), expected.name, expected.jointCount);
  }
  if (expected.frameCount > 0 && expected.frameCount != loaded.motion.frameCount()) {
    return fmt::format("{} has {} frames, but clip \"{}\" had {}", loaded.sourcePath,
                       loaded.motion.frameCount(), expected.name, expected.frameCount);
  }
  return std::nullopt;
}

}  // namespace chaoreo
