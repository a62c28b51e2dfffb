#pragma once
// Runs a command with limits on its time and memory, as `timeout` and `prlimit --as` would,
// and measures it: wall time, peak resident memory (from wait4's rusage), exit status.
// Several can run at once (start them all, then wait for each).

#include <string>
#include <vector>

namespace chaoreo::testing {

struct GuardedResult {
  int exitCode = -1;      // -1 when killed by a signal
  int signal = 0;         // the signal that ended it, 0 if it exited
  bool timedOut = false;  // killed by us at the time limit
  double seconds = 0.0;     // wall time
  double cpuSeconds = 0.0;  // user + system time of the process
  long long maxRssBytes = 0;
  std::string out;
  std::string err;
};

struct GuardedLimits {
  double seconds = 10.0;  // wall time, then SIGKILL
  long long addressSpaceBytes = 0;  // RLIMIT_AS in the child; 0: none (sanitizer builds)
};

class GuardedRun {
 public:
  // Starts argv[0] (a path) with argv; stdout and stderr go to temporary files.
  GuardedRun(std::vector<std::string> argv, GuardedLimits limits);
  ~GuardedRun();
  GuardedRun(const GuardedRun&) = delete;
  GuardedRun& operator=(const GuardedRun&) = delete;

  // Waits (killing the process at the time limit) and returns what happened. Call once.
  GuardedResult wait();

  // Sends `sig` to the process (SIGKILL: a crash at an arbitrary moment).
  void signal(int sig);

 private:
  int pid_ = -1;
  GuardedLimits limits_;
  std::string outPath_;
  std::string errPath_;
  double started_ = 0.0;
};

// True when this binary was built with AddressSanitizer (whose shadow memory needs a huge
// address space, so RLIMIT_AS cannot be used, and which runs everything 2-3 times slower).
bool builtWithSanitizers();

}  // namespace chaoreo::testing
