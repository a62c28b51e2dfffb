#include "ui/timeline/ruler_labels.h"

#include <algorithm>

namespace chaoreo {
namespace {

constexpr double kGap = 4.0;  // the least space between two labels, so they read as two

bool overlapsAny(const QRectF& box, const std::vector<RulerLabel>& placed) {
  const QRectF padded = box.adjusted(-kGap, 0, kGap, 0);
  return std::any_of(placed.begin(), placed.end(),
                     [&](const RulerLabel& other) { return padded.intersects(other.box); });
}

}  // namespace

bool placeBesideTick(RulerLabel label, double tickX, const QRectF& area,
                     std::vector<RulerLabel>& placed) {
  if (label.box.right() > area.right()) label.box.moveRight(tickX - 3.0);
  if (label.box.left() < area.left() || label.box.right() > area.right()) return false;
  if (overlapsAny(label.box, placed)) return false;
  placed.push_back(std::move(label));
  return true;
}

std::vector<RulerLabel> placeCountLabels(const std::vector<CountTick>& ticks,
                                         const QFontMetrics& metrics, const QRectF& area) {
  auto labelFor = [&](const CountTick& tick) {
    RulerLabel label;
    label.downbeat = tick.count == 1;
    label.text = label.downbeat ? QString("1·%1").arg(tick.eight) : QString::number(tick.count);
    label.box = QRectF(tick.x + 3.0, area.top() + 3.0, metrics.horizontalAdvance(label.text),
                       metrics.height());
    return label;
  };
  std::vector<RulerLabel> placed;
  // The "1"s first: they say where each eight starts, the labels a dancer reads the ruler by.
  for (const CountTick& tick : ticks) {
    if (tick.count == 1) placeBesideTick(labelFor(tick), tick.x, area, placed);
  }
  const std::size_t downbeats = placed.size();
  for (const CountTick& tick : ticks) {
    if (tick.count != 1) placeBesideTick(labelFor(tick), tick.x, area, placed);
  }
  // Back into x order, for painting and for tests that read them left to right.
  std::inplace_merge(
      placed.begin(), placed.begin() + static_cast<std::ptrdiff_t>(downbeats), placed.end(),
      [](const RulerLabel& a, const RulerLabel& b) { return a.box.left() < b.box.left(); });
  return placed;
}

}  // namespace chaoreo
