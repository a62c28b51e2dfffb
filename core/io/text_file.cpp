#include "core/io/text_file.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/io/atomic_file_set.h"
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
    throw FileError(path.string(), 0, "short read (the file shrank while it was read)");
  }
  // Files such as /proc/cpuinfo report a size of 0 but have contents: read on to the end,
  // still within the limit.
  std::array<char, 65536> chunk{};
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    data.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (data.size() > maxBytes) {
      throw FileError(path.string(), 0,
                      "file is over the limit of " + std::to_string(maxBytes) + " bytes");
    }
  }
  return data;
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  const PendingFile file{path, contents};
  writeFileSetAtomically(std::span(&file, 1));
}

}  // namespace chaoreo
