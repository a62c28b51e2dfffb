#pragma once
// What the timeline draws of the music: the waveform (a min/max envelope per pixel column,
// from the WaveformSummary pyramid, so any zoom costs a few buckets a column) and the beats
// with their counts 1-8, the "1"s tall and numbered by eight. Plain painting functions for
// TimelineRuler, which owns the layout and the mouse.

#include <QRect>

#include "core/audio/beat_grid.h"
#include "core/audio/waveform_summary.h"
#include "ui/timeline/ruler_labels.h"

class QPainter;

namespace chaoreo {

// The ruler's horizontal mapping of dance time (seconds from frame 0) to pixels.
struct TimelineScale {
  double left = 0.0;  // x of frame 0
  double pixelsPerSecond = 1.0;

  double xFor(double danceSeconds) const { return left + danceSeconds * pixelsPerSecond; }
  double secondsAt(double x) const { return (x - left) / pixelsPerSecond; }
};

// The waveform of the sound under [0, endSeconds] of the dance; a dim "decoding" or
// "file missing" note when `waveform` is null.
void paintWaveform(QPainter& painter, const QRect& area, const WaveformSummary* waveform,
                   const BeatGrid& grid, const TimelineScale& scale, double endSeconds,
                   const QString& note);

// The music's beats in [0, endSeconds] as count ticks: counts 1-8 from grid.oneBeat.
std::vector<CountTick> beatCountTicks(const BeatGrid& grid, const TimelineScale& scale,
                                      double endSeconds);

// The count row: every tick ("1"s tall), and the labels placeCountLabels kept.
void paintCountRow(QPainter& painter, const QRect& area, const std::vector<CountTick>& ticks,
                   const std::vector<RulerLabel>& labels);

// The beat whose count-1 tick is within `tolerance` pixels of x (the one a drag grabs), or -1.
int countOneNear(const BeatGrid& grid, const TimelineScale& scale, double x, double tolerance);

}  // namespace chaoreo
