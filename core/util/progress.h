#pragma once
// How long jobs (training, search, export) report progress and learn they must stop.
// The GUI passes a callback that posts to its thread and a flag its Cancel button sets;
// the CLI passes nothing. Jobs call `check()` often enough to stop within ~100 ms.

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string_view>

namespace chaoreo {

// Thrown by Progress::check() when the user cancelled; callers treat it as "no result".
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

struct Progress {
  // fraction in [0, 1]; stage names what is being done ("vocabulary", "graphs", ...).
  std::function<void(double fraction, std::string_view stage)> onProgress;
  const std::atomic<bool>* cancelRequested = nullptr;

  bool cancelled() const {
    return cancelRequested && cancelRequested->load(std::memory_order_relaxed);
  }
  void report(double fraction, std::string_view stage) const {
    if (onProgress) onProgress(fraction, stage);
  }
  // Throws Cancelled if cancellation was requested.
  void check() const {
    if (cancelled()) throw Cancelled();
  }
};

}  // namespace chaoreo
