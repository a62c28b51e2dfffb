#include "core/io/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/io/file_error.h"

namespace chaoreo {

std::filesystem::path OutputLock::lockPathFor(const std::filesystem::path& output) {
  const std::filesystem::path dir = output.has_parent_path() ? output.parent_path() : ".";
  return dir / ("." + output.filename().string() + ".lock");
}

OutputLock::OutputLock(const std::filesystem::path& output) {
  const std::filesystem::path lock = lockPathFor(output);
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw FileError(output.string(), 0,
                    "cannot create the lock file " + lock.string() + ": " + std::strerror(errno));
  }
  while (::flock(fd_, LOCK_EX) != 0) {
    if (errno == EINTR) continue;
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw FileError(output.string(), 0, "cannot lock " + lock.string() + ": " + why);
  }
}

OutputLock::~OutputLock() {
  // Closing the descriptor releases the flock. The file stays: removing it would let a
  // writer that opened it just before lock an inode no one else sees.
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace chaoreo
