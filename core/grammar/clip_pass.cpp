#include "core/grammar/clip_pass.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

namespace chaoreo {

void ClipPass::run() const {
  const std::size_t count = source->clipCount();
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards turn, stop, firstError
  std::condition_variable turnChanged;
  std::size_t turn = 0;  // InOrder: the clip whose turn it is
  bool stop = false;
  std::exception_ptr firstError;
  const bool inOrder = order == ClipOrder::InOrder;
  const auto* readings = inOrder ? dynamic_cast<const ClipReadingSource*>(source) : nullptr;

  const auto fail = [&](std::exception_ptr error) {
    {
      const std::lock_guard lock(mutex);
      if (!firstError) firstError = error;
      stop = true;
    }
    turnChanged.notify_all();
  };
  const auto waitTurn = [&](std::size_t i) {
    std::unique_lock lock(mutex);
    turnChanged.wait(lock, [&] { return turn == i || stop; });
    return !stop;
  };
  const auto endTurn = [&] {
    {
      const std::lock_guard lock(mutex);
      ++turn;
    }
    turnChanged.notify_all();
  };
  // Hands clip i over (in its turn when in order); false when the pass is stopping.
  const auto deliver = [&](std::size_t i, const ClipReading* clip, const std::string& problem,
                           int worker) {
    if (inOrder && !waitTurn(i)) return false;
    bool ok = true;
    try {
      use(i, clip, problem, worker);
    } catch (...) {
      fail(std::current_exception());
      ok = false;
    }
    if (inOrder) endTurn();
    return ok;
  };
  const auto work = [&](int worker) {
    for (;;) {
      {
        const std::lock_guard lock(mutex);
        if (stop) return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      if (!only.empty() && !only[i]) {
        if (inOrder && waitTurn(i)) endTurn();
        continue;
      }
      bool delivered = false;
      bool ok = true;
      try {
        if (readings) {
          readings->withReading(i, [&](const ClipReading& reading) {
            delivered = true;
            ok = deliver(i, &reading, {}, worker);
          });
        } else {
          source->withClip(i, [&](const Clip& clip) {
            delivered = true;
            const WholeClipReading reading(clip);
            ok = deliver(i, &reading, {}, worker);
          });
        }
      } catch (const std::exception& e) {
        if (!delivered) ok = deliver(i, nullptr, e.what(), worker);
      } catch (...) {
        if (!delivered) ok = deliver(i, nullptr, "unknown error", worker);
      }
      if (!ok) return;
    }
  };
  const int workers = std::clamp(threads, 1, static_cast<int>(std::max<std::size_t>(1, count)));
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work, t);
  work(0);  // the calling thread reads too
  for (std::thread& t : pool) t.join();
  if (firstError) std::rethrow_exception(firstError);
}

}  // namespace chaoreo
