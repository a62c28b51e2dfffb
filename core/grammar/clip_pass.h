#pragma once
// One pass over a ClipSource on worker threads: the clips are read (parsed, converted) in
// parallel, and each is handed to `use` with the index of the worker holding it.
// In order, `use` sees clip 0, 1, 2, ... one at a time (a seeded sample must not depend on
// which worker read what); otherwise each clip as soon as it is read (per-worker tallies).
// In order, a source that offers readings (ClipReadingSource) hands them over unconverted;
// otherwise the reading holds the whole clip (whole() is never null). A clip that cannot be
// read is handed over as null with the problem; what `use` throws stops
// the pass (the workers finish the clip they hold) and is rethrown, the first one only.

#include <functional>
#include <string>
#include <vector>

#include "core/grammar/clip_reading.h"
#include "core/grammar/clip_source.h"

namespace chaoreo {

enum class ClipOrder { InOrder, AsRead };

struct ClipPass {
  const ClipSource* source = nullptr;
  int threads = 1;
  ClipOrder order = ClipOrder::AsRead;
  // Empty, or one flag per clip: only the clips flagged are read.
  std::vector<bool> only;
  // (clip index, reading or null, problem when null, worker in [0, threads))
  std::function<void(std::size_t, const ClipReading*, const std::string&, int)> use;

  void run() const;
};

}  // namespace chaoreo
