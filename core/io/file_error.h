#pragma once
// The error every reader throws: which file, which line (0 when not line-based), what is wrong.

#include <stdexcept>
#include <string>

namespace chaoreo {

class FileError : public std::runtime_error {
 public:
  FileError(std::string path, int line, std::string problem);

  const std::string& path() const { return path_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  int line_;
  std::string problem_;
};

}  // namespace chaoreo
