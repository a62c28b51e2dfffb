#include "core/project/autosave.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <system_error>

#include "core/io/file_error.h"
#include "core/io/text_file.h"
#include "core/project/project_file.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::string_view kAutosaveSuffix = ".autosave";

// True when no process `pid` exists (its editor crashed or quit); this process is never gone.
bool processIsGone(long long pid) {
  if (pid == ::getpid()) return false;
  if (pid <= 0) return true;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

// A stable per-user file name for a project: FNV-1a of its absolute path plus its name.
fs::path perUserPathFor(const fs::path& projectPath) {
  const std::string key = fs::absolute(projectPath).lexically_normal().string();
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : key) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return perUserAutosaveFolder() / fmt::format("project-{:016x}-{}{}", hash,
                                               projectPath.filename().string(), kAutosaveSuffix);
}

bool folderIsWritable(const fs::path& folder) {
  return ::access(folder.empty() ? "." : folder.c_str(), W_OK) == 0;
}

std::optional<fs::file_time_type> modificationTime(const fs::path& path) {
  std::error_code ec;
  const auto time = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return time;
}

}  // namespace

fs::path perUserAutosaveFolder() {
  if (const char* state = std::getenv("XDG_STATE_HOME"); state && *state) {
    return fs::path(state) / "chaoreo" / "autosave";
  }
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : "/tmp") / ".local" / "state" / "chaoreo" / "autosave";
}

fs::path autosavePathBeside(const fs::path& projectPath) {
  return projectPath.parent_path() /
         ("." + projectPath.filename().string() + std::string(kAutosaveSuffix));
}

fs::path untitledAutosavePath() {
  return perUserAutosaveFolder() /
         fmt::format("untitled-{}{}{}", ::getpid(), kProjectFileExtension, kAutosaveSuffix);
}

fs::path writeAutosave(const Project& project, const fs::path& projectPath) {
  fs::path target;
  if (projectPath.empty()) {
    target = untitledAutosavePath();
  } else if (folderIsWritable(projectPath.parent_path())) {
    target = autosavePathBeside(projectPath);
  } else {
    target = perUserPathFor(projectPath);
  }
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec)
    throw FileError(target.parent_path().string(), 0, "cannot create folder: " + ec.message());

  const fs::path baseDir =
      projectPath.empty() ? fs::path() : fs::absolute(projectPath).parent_path();
  json document;
  try {
    document = projectToJson(project, baseDir);
  } catch (const std::invalid_argument& e) {
    throw FileError(target.string(), 0, std::string("not autosaved: ") + e.what());
  }
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  document["autosave"] = {
      {"projectPath",
       projectPath.empty() ? "" : fs::absolute(projectPath).lexically_normal().string()},
      {"pid", static_cast<long long>(::getpid())},
      {"savedAtUnixMs", std::chrono::duration_cast<std::chrono::milliseconds>(now).count()}};
  writeFileAtomically(target, document.dump(1) + "\n");
  removeStaleSaveTemporaries(target);
  return target;
}

void discardAutosave(const fs::path& projectPath) {
  std::error_code ec;
  if (projectPath.empty()) {
    fs::remove(untitledAutosavePath(), ec);
    return;
  }
  fs::remove(autosavePathBeside(projectPath), ec);
  fs::remove(perUserPathFor(projectPath), ec);
}

RecoveryCandidate readAutosave(const fs::path& autosavePath) {
  // The project reader's limits: an autosave is a project with one more member.
  const json document = readJsonFile(autosavePath, projectJsonLimits(), "autosave");
  auto info = document.is_object() ? document.find("autosave") : document.end();
  if (info == document.end() || !info->is_object() || !info->contains("projectPath") ||
      !(*info)["projectPath"].is_string()) {
    throw FileError(autosavePath.string(), 0, "not an autosave (no \"autosave.projectPath\")");
  }
  RecoveryCandidate candidate;
  candidate.autosavePath = autosavePath;
  candidate.projectPath = (*info)["projectPath"].get<std::string>();
  const fs::path baseDir =
      candidate.projectPath.empty() ? fs::path() : candidate.projectPath.parent_path();
  candidate.project = projectFromJson(document, baseDir, autosavePath.string());
  return candidate;
}

std::optional<RecoveryCandidate> findRecovery(const fs::path& projectPath) {
  const auto projectTime = modificationTime(projectPath);
  std::optional<RecoveryCandidate> best;
  std::optional<fs::file_time_type> bestTime;
  for (const fs::path& autosave : {autosavePathBeside(projectPath), perUserPathFor(projectPath)}) {
    const auto time = modificationTime(autosave);
    if (!time || (projectTime && *time <= *projectTime)) continue;
    if (bestTime && *time <= *bestTime) continue;
    try {
      RecoveryCandidate candidate = readAutosave(autosave);
      candidate.reason =
          projectTime ? "the autosave is newer than the project" : "the project file is gone";
      best = std::move(candidate);
      bestTime = time;
    } catch (const FileError&) {
      // A corrupt autosave is no recovery; the project itself is intact.
    }
  }
  return best;
}

std::vector<RecoveryCandidate> findOrphanedAutosaves() {
  std::vector<std::pair<fs::file_time_type, RecoveryCandidate>> found;
  std::error_code ec;
  for (fs::directory_iterator it(perUserAutosaveFolder(), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.ends_with(kAutosaveSuffix)) continue;
    try {
      const json document = readJsonFile(it->path(), projectJsonLimits(), "autosave");
      if (!document.is_object() || !document.contains("autosave")) continue;
      const json& info = document["autosave"];
      if (!info.contains("pid") || !info["pid"].is_number_integer()) continue;
      if (!processIsGone(info["pid"].get<long long>())) continue;
      RecoveryCandidate candidate = readAutosave(it->path());
      if (!candidate.projectPath.empty()) {
        // Offered only if newer than its project (the same rule as findRecovery).
        const auto projectTime = modificationTime(candidate.projectPath);
        const auto time = modificationTime(it->path());
        if (projectTime && time && *time <= *projectTime) continue;
      }
      candidate.reason = candidate.projectPath.empty() ? "an untitled session was not saved"
                                                       : "the editor stopped before saving";
      found.emplace_back(modificationTime(it->path()).value_or(fs::file_time_type{}),
                         std::move(candidate));
    } catch (const FileError&) {
      continue;
    }
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<RecoveryCandidate> out;
  for (auto& entry : found) out.push_back(std::move(entry.second));
  return out;
}

}  // namespace chaoreo
