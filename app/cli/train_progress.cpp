#include "app/cli/train_progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace chaoreo::cli {

namespace {

std::string clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

std::string count(double n) {
  if (n >= 1e6) return fmt::format("{:.1f} M", n / 1e6);
  if (n >= 1e4) return fmt::format("{:.0f} k", n / 1e3);
  return fmt::format("{:.0f}", n);
}

const char* passName(int pass) {
  return pass == 1 ? "sampling" : "counting";
}

}  // namespace

ProgressStyle progressStyle(const std::string& option, bool json) {
  if (option == "bar") return ProgressStyle::Bar;
  if (option == "lines") return ProgressStyle::Lines;
  if (option == "none") return ProgressStyle::None;
  if (isatty(STDERR_FILENO)) return ProgressStyle::Bar;
  return json ? ProgressStyle::None : ProgressStyle::SlowLines;
}

void TrainProgress::update(const ClipProgress& progress) {
  if (style_ == ProgressStyle::None) return;
  const auto now = std::chrono::steady_clock::now();
  if (progress.pass != pass_) {
    if (barShown_) std::fputs("\n", stderr);
    barShown_ = false;
    pass_ = progress.pass;
    linesShown_ = false;
    passStart_ = now;
    lastDraw_ = now;
  }
  const bool passDone = progress.clipsDone >= progress.clipCount;
  const auto sinceDraw = std::chrono::duration<double>(now - lastDraw_).count();
  const double every = style_ == ProgressStyle::Bar ? 0.1 : 5.0;
  if (!passDone && sinceDraw < every) return;
  // A quick pass (a few clips) needs no line in a log: only the summary says it happened.
  const double inPass = std::chrono::duration<double>(now - passStart_).count();
  if (style_ == ProgressStyle::SlowLines && passDone && !linesShown_ && inPass < 2.0) return;
  lastDraw_ = now;
  draw(progress, passDone);
}

void TrainProgress::draw(const ClipProgress& progress, bool passDone) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - passStart_).count();
  const double fraction = progress.clipCount > 0 ? static_cast<double>(progress.clipsDone) /
                                                       static_cast<double>(progress.clipCount)
                                                 : 1.0;
  const double rate = elapsed > 0 ? static_cast<double>(progress.framesDone) / elapsed : 0.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  const std::string figures = fmt::format(
      "{} {}/{} clips, {} frames, {} frames/s, {} {}", passName(progress.pass), progress.clipsDone,
      progress.clipCount, count(static_cast<double>(progress.framesDone)), count(rate),
      passDone ? "took" : "ETA", clock(passDone ? elapsed : eta));
  if (style_ == ProgressStyle::Bar) {
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(fraction * kWidth);
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                            std::string(static_cast<std::size_t>(kWidth - filled), '.');
    fmt::print(stderr, "\r[{}] {:3.0f}% {}\x1b[K", bar, fraction * 100, figures);
    barShown_ = true;
    if (passDone) {
      std::fputs("\n", stderr);
      barShown_ = false;
    }
  } else {
    fmt::print(stderr, "{:3.0f}% {}\n", fraction * 100, figures);
    linesShown_ = true;
  }
  std::fflush(stderr);
}

void TrainProgress::clearLine() {
  if (barShown_) {
    std::fputs("\r\x1b[K", stderr);
    barShown_ = false;
  }
}

void TrainProgress::finish() {
  if (barShown_) std::fputs("\n", stderr);
  barShown_ = false;
}

}  // namespace chaoreo::cli
