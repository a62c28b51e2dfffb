#include "core/io/atomic_file_set.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "core/io/file_error.h"

namespace chaoreo {

namespace {

namespace fs = std::filesystem;

// Writes and flushes one temporary file; on failure removes it and returns why.
std::string writeTemporary(const fs::path& temp, std::string_view contents) {
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return std::string("cannot create: ") + std::strerror(errno);
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(temp.c_str());
      return "write failed: " + why;
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(temp.c_str());
    return "flush failed: " + why;
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    return "flush failed: " + why;
  }
  return {};
}

fs::path folderOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

void syncFolder(const fs::path& dir) {
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

fs::path backupPathFor(const fs::path& path) {
  return path.string() + ".old-" + std::to_string(::getpid());
}

}  // namespace

fs::path temporaryPathFor(const fs::path& path) {
  return path.string() + ".tmp-" + std::to_string(::getpid());
}

void writeFileSetAtomically(std::span<const PendingFile> files) {
  std::vector<fs::path> temps;
  temps.reserve(files.size());
  const auto removeTemps = [&temps](std::size_t from) {
    for (std::size_t i = from; i < temps.size(); ++i) ::unlink(temps[i].c_str());
  };
  for (const PendingFile& file : files) {
    temps.push_back(temporaryPathFor(file.path));
    const std::string why = writeTemporary(temps.back(), file.contents);
    if (!why.empty()) {
      temps.pop_back();
      removeTemps(0);
      throw FileError(file.path.string(), 0, why);
    }
  }
  // A single file needs no backup: one rename is atomic.
  std::vector<bool> backedUp(files.size(), false);
  if (files.size() > 1) {
    for (std::size_t i = 0; i < files.size(); ++i) {
      const fs::path backup = backupPathFor(files[i].path);
      ::unlink(backup.c_str());
      backedUp[i] = ::link(files[i].path.c_str(), backup.c_str()) == 0;
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (::rename(temps[i].c_str(), files[i].path.c_str()) == 0) continue;
    const std::string why = std::strerror(errno);
    removeTemps(i);
    // Put back what this call already replaced: the old file where there was one, nothing
    // where there was none.
    for (std::size_t k = 0; k < i; ++k) {
      if (backedUp[k]) {
        ::rename(backupPathFor(files[k].path).c_str(), files[k].path.c_str());
      } else {
        ::unlink(files[k].path.c_str());
      }
    }
    for (std::size_t k = i; k < files.size(); ++k) {
      if (backedUp[k]) ::unlink(backupPathFor(files[k].path).c_str());
    }
    throw FileError(files[i].path.string(), 0, "rename failed: " + why);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (backedUp[i]) ::unlink(backupPathFor(files[i].path).c_str());
  }
  // Make the renames themselves durable.
  std::set<fs::path> folders;
  for (const PendingFile& file : files) folders.insert(folderOf(file.path));
  for (const fs::path& dir : folders) syncFolder(dir);
}

}  // namespace chaoreo
