#include "core/io/file_error.h"

#include <fmt/format.h>

namespace chaoreo {

namespace {
std::string describe(const std::string& path, int line, const std::string& problem) {
  return line > 0 ? fmt::format("{}:{}: {}", path, line, problem) : fmt::format("{}: {}", path, problem);
}
}  // namespace

FileError::FileError(std::string path, int line, std::string problem)
    : std::runtime_error(describe(path, line, problem)),
      path_(std::move(path)),
      line_(line),
      problem_(std::move(problem)) {}

}  // namespace chaoreo
