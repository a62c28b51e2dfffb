#pragma once
// The CLI under test, run with bounds so that a regression hangs no one: 20 s, and 4 GiB of
// address space (not under AddressSanitizer, whose shadow memory needs far more). Shared by the
// robustness tests; CHAOREO_CLI_UNDER_TEST points them at another build (an old main's CLI, to
// show a regression test fails there: docs/robustness.md).

#include <cstdlib>
#include <string>

#include "tests/support/guarded_run.h"
#include "tests/support/run_command.h"

namespace chaoreo::testing {

inline std::string cliUnderTest() {
  const char* other = std::getenv("CHAOREO_CLI_UNDER_TEST");
  return other && *other ? other : CHAOREO_CLI;
}

inline CommandResult runBoundedCli(const std::string& arguments) {
  const std::string memory = builtWithSanitizers() ? "" : "prlimit --as=4294967296 ";
  return runCommand("timeout -s KILL 20 " + memory + shellQuote(cliUnderTest()) + " " + arguments);
}

}  // namespace chaoreo::testing
