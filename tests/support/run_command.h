#pragma once
// Runs a command line through the shell and captures its exit status, stdout and stderr.
// For CLI tests that exercise the real chaoreo-cli binary.

#include <string>

namespace chaoreo::testing {

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

CommandResult runCommand(const std::string& commandLine);

// Quotes `arg` for /bin/sh.
std::string shellQuote(const std::string& arg);

}  // namespace chaoreo::testing
