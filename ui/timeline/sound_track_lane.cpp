#include "ui/timeline/sound_track_lane.h"

#include <QFontMetrics>
#include <QPainter>
#include <QString>
#include <algorithm>
#include <cmath>

namespace chaoreo {
namespace {

const QColor kWaveBackground(28, 30, 34);
const QColor kWave(96, 170, 150);
const QColor kDownbeat(250, 170, 90);
const QColor kBeat(150, 140, 120);

// Eight number of beat i, 1-based from the "1"; counts before the first "1" belong to eight 0.
int eightOf(const BeatGrid& grid, int beat) {
  const int k = beat - grid.oneBeat;
  return (k >= 0 ? k / 8 : (k - 7) / 8) + 1;
}

}  // namespace

void paintWaveform(QPainter& painter, const QRect& area, const WaveformSummary* waveform,
                   const BeatGrid& grid, const TimelineScale& scale, double endSeconds,
                   const QString& note) {
  painter.fillRect(area, kWaveBackground);
  if (!waveform || waveform->empty()) {
    painter.setPen(kBeat);
    painter.drawText(area.adjusted(static_cast<int>(scale.left), 0, 0, 0),
                     Qt::AlignVCenter | Qt::AlignLeft, note);
    return;
  }
  const int first = static_cast<int>(std::floor(scale.xFor(0.0)));
  const int last = static_cast<int>(std::ceil(scale.xFor(endSeconds)));
  const int columns = std::max(last - first, 1);
  // Column c covers dance time [secondsAt(first + c), secondsAt(first + c + 1)), which plays
  // sound time + offset.
  const double begin = scale.secondsAt(first) + grid.offsetSeconds;
  const double end = scale.secondsAt(first + columns) + grid.offsetSeconds;
  const std::vector<MinMax> envelope = waveform->envelope(begin, end, columns);
  const double middle = area.center().y() + 0.5;
  const double half = area.height() / 2.0 - 1.0;
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setPen(kWave);
  for (int c = 0; c < columns; ++c) {
    const MinMax& m = envelope[static_cast<std::size_t>(c)];
    const double top = middle - std::clamp(m.max, -1.0f, 1.0f) * half;
    const double bottom = middle - std::clamp(m.min, -1.0f, 1.0f) * half;
    const int x = first + c;
    // A silent column still shows a hairline, so the sound's extent is visible.
    painter.drawLine(x, static_cast<int>(std::floor(top)), x,
                     static_cast<int>(std::max(std::ceil(bottom), std::floor(top))));
  }
  painter.restore();
}

std::vector<CountTick> beatCountTicks(const BeatGrid& grid, const TimelineScale& scale,
                                      double endSeconds) {
  std::vector<CountTick> ticks;
  for (int i = 0; i < static_cast<int>(grid.beatTimes.size()); ++i) {
    const double t = grid.danceTime(i);
    if (t < 0.0) continue;
    if (t > endSeconds + 1e-9) break;
    ticks.push_back({scale.xFor(t), grid.countOf(i), eightOf(grid, i)});
  }
  return ticks;
}

void paintCountRow(QPainter& painter, const QRect& area, const std::vector<CountTick>& ticks,
                   const std::vector<RulerLabel>& labels) {
  painter.fillRect(area, QColor(30, 32, 36));
  for (const CountTick& tick : ticks) {
    const bool downbeat = tick.count == 1;
    painter.setPen(downbeat ? kDownbeat : kBeat);
    painter.drawLine(QPointF(tick.x, area.top()),
                     QPointF(tick.x, area.top() + (downbeat ? area.height() : 5)));
  }
  const QFontMetrics metrics(painter.font());
  for (const RulerLabel& label : labels) {
    painter.setPen(label.downbeat ? kDownbeat : kBeat);
    painter.drawText(QPointF(label.box.left(), label.box.top() + metrics.ascent()), label.text);
  }
}

int countOneNear(const BeatGrid& grid, const TimelineScale& scale, double x, double tolerance) {
  int best = -1;
  double bestDistance = tolerance;
  for (int i = 0; i < static_cast<int>(grid.beatTimes.size()); ++i) {
    if (grid.countOf(i) != 1) continue;
    const double distance = std::abs(scale.xFor(grid.danceTime(i)) - x);
    if (distance <= bestDistance) {
      best = i;
      bestDistance = distance;
    }
  }
  return best;
}

}  // namespace chaoreo
