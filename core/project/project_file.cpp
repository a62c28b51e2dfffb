#include "core/project/project_file.h"

#include <fmt/format.h>
#include <signal.h>

#include <cerrno>
#include <charconv>
#include <stdexcept>
#include <system_error>

#include "core/io/atomic_file_set.h"
#include "core/io/file_error.h"
#include "core/io/json_document.h"
#include "core/io/output_lock.h"
#include "core/io/text_file.h"

namespace chaoreo {

namespace fs = std::filesystem;
using nlohmann::json;

std::string formatProject(const Project& project, const fs::path& baseDir) {
  return projectToJson(project, baseDir).dump(1) + "\n";
}

Project parseProject(std::string_view text, const fs::path& baseDir, const std::string& fileName) {
  if (text.size() > kMaxProjectBytes) {
    throw FileError(fileName, 0,
                    fmt::format("{} bytes, over the limit of {}", text.size(), kMaxProjectBytes));
  }
  // Nesting is refused before parsing (the free-form "editor" object could otherwise hold
  // brackets nested so deep that writing the project back recurses off the stack).
  const json document = parseJsonDocument(text, fileName, projectJsonLimits(), "project");
  return projectFromJson(document, baseDir, fileName);
}

void saveProject(const fs::path& path, const Project& project) {
  std::string text;
  try {
    text = formatProject(project, path.parent_path());
  } catch (const std::invalid_argument& e) {
    throw FileError(path.string(), 0, std::string("not saved: ") + e.what());
  }
  writeFileAtomically(path, text);
  removeStaleSaveTemporaries(path);
}

void saveProjectWithModel(const fs::path& path, const Project& project,
                          std::string_view modelText) {
  if (modelText.empty()) return saveProject(path, project);
  std::string text;
  try {
    text = formatProject(project, path.parent_path());
  } catch (const std::invalid_argument& e) {
    throw FileError(path.string(), 0, std::string("not saved: ") + e.what());
  }
  const OutputLock lock(path);
  const PendingFile files[] = {{project.model.path, modelText}, {path, text}};
  writeFileSetAtomically(files);
  removeStaleSaveTemporaries(path);
  removeStaleSaveTemporaries(project.model.path);
}

Project loadProject(const fs::path& path) {
  const std::string text = readWholeFile(path, kMaxProjectBytes);
  return parseProject(text, fs::absolute(path).parent_path(), path.string());
}

int removeStaleSaveTemporaries(const fs::path& path) {
  std::error_code ec;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string prefix = path.filename().string() + ".tmp-";
  int removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    int pid = 0;
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size();
    const auto [ptr, err] = std::from_chars(first, last, pid);
    if (err != std::errc() || ptr != last || pid <= 0) continue;
    // kill(pid, 0) fails with ESRCH only when no such process exists.
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code removeError;
    if (fs::remove(it->path(), removeError)) ++removed;
  }
  return removed;
}

}  // namespace chaoreo
