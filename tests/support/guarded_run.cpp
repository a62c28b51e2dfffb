#include "tests/support/guarded_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace chaoreo::testing {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string tempName(const char* what) {
  static std::atomic<int> counter{0};
  return "/tmp/chaoreo-guarded-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
         "." + what;
}

}  // namespace

bool builtWithSanitizers() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

GuardedRun::GuardedRun(std::vector<std::string> argv, GuardedLimits limits)
    : limits_(limits), outPath_(tempName("out")), errPath_(tempName("err")) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  started_ = now();
  pid_ = ::fork();
  if (pid_ == 0) {
    const int out = ::open(outPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    if (limits.addressSpaceBytes > 0) {
      const rlimit as{static_cast<rlim_t>(limits.addressSpaceBytes),
                      static_cast<rlim_t>(limits.addressSpaceBytes)};
      ::setrlimit(RLIMIT_AS, &as);
    }
    ::execv(args[0], args.data());
    ::_exit(127);
  }
}

GuardedRun::~GuardedRun() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  ::unlink(outPath_.c_str());
  ::unlink(errPath_.c_str());
}

void GuardedRun::signal(int sig) {
  if (pid_ > 0) ::kill(pid_, sig);
}

GuardedResult GuardedRun::wait() {
  GuardedResult result;
  int status = 0;
  rusage usage{};
  while (true) {
    const pid_t done = ::wait4(pid_, &status, WNOHANG, &usage);
    if (done == pid_) break;
    if (now() - started_ > limits_.seconds) {
      result.timedOut = true;
      ::kill(pid_, SIGKILL);
      ::wait4(pid_, &status, 0, &usage);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  pid_ = -1;
  result.seconds = now() - started_;
  result.maxRssBytes = static_cast<long long>(usage.ru_maxrss) * 1024;  // KiB on Linux
  result.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                      1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.out = slurp(outPath_);
  result.err = slurp(errPath_);
  return result;
}

}  // namespace chaoreo::testing
