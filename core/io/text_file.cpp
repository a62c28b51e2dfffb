#include "core/io/text_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/io/file_error.h"

namespace chaoreo {

std::string readWholeFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw FileError(path.string(), 0,
                    std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(path.string(), 0, "cannot read size: " + ec.message());
  if (size > maxBytes) {
    throw FileError(path.string(), 0,
                    "file is " + std::to_string(size) + " bytes, over the limit of " +
                        std::to_string(maxBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string(), 0, std::string("cannot open: ") + std::strerror(errno));
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    throw FileError(path.string(), 0, "short read");
  }
  return data;
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  const std::filesystem::path temp = path.string() + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileError(path.string(), 0, std::string("cannot create: ") + std::strerror(errno));
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(temp.c_str());
      throw FileError(path.string(), 0, "write failed: " + why);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    throw FileError(path.string(), 0, "flush failed: " + why);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(temp.c_str());
    throw FileError(path.string(), 0, "rename failed: " + why);
  }
  // Make the rename itself durable.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace chaoreo
