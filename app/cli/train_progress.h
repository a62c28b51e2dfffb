#pragma once
// What `chaoreo-cli train` shows while it reads a library: on a terminal a bar per pass with
// clips, frames, rate and ETA, redrawn in place; otherwise (a log, a pipe) a plain line every
// few seconds and one when a pass ends, so a long run in a script still says where it is.

#include <chrono>
#include <cstddef>
#include <string>

#include "core/grammar/training_job.h"

namespace chaoreo::cli {

// Lines: a line every 5 s and at the end of each pass. SlowLines (a log, by default): the
// same, except that a pass over within 2 s prints nothing (the summary says it happened).
enum class ProgressStyle { Bar, Lines, SlowLines, None };

class TrainProgress {
 public:
  explicit TrainProgress(ProgressStyle style) : style_(style) {}
  // Called after each clip (TrainingJob::onClip).
  void update(const ClipProgress& progress);
  // Clears the bar before other text goes to stderr (warnings, the end of a run).
  void clearLine();
  void finish();

 private:
  void draw(const ClipProgress& progress, bool passDone);

  ProgressStyle style_;
  int pass_ = 0;
  std::chrono::steady_clock::time_point passStart_;
  std::chrono::steady_clock::time_point lastDraw_;
  bool barShown_ = false;
  bool linesShown_ = false;  // in this pass
};

// auto: a bar when stderr is a terminal; else lines, unless the output is --json (a program
// reading it wants JSON only).
ProgressStyle progressStyle(const std::string& option, bool json);

}  // namespace chaoreo::cli
