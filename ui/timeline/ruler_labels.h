#pragma once
// Where the timeline's text goes, worked out before painting so that no two labels overlap
// and none is cut at the widget's edge (tests check the boxes). Dance counts: every "1·n"
// that has room first, then the other counts in the gaps left; labels that do not fit are
// left out, their ticks stay.

#include <QFontMetrics>
#include <QRectF>
#include <QString>
#include <vector>

namespace chaoreo {

// One beat tick of the count row: where it is, its count 1-8 and which eight it opens.
struct CountTick {
  double x = 0.0;
  int count = 1;
  int eight = 1;
};

struct RulerLabel {
  QString text;
  QRectF box;  // where the text is drawn, in widget pixels
  bool downbeat = false;
};

// The count labels for `ticks` (in x order) in the row `area`: each just right of its tick,
// "1·n" on downbeats, kept only where it overlaps no kept label and fits inside `area`.
std::vector<RulerLabel> placeCountLabels(const std::vector<CountTick>& ticks,
                                         const QFontMetrics& metrics, const QRectF& area);

// Keeps `label` if it fits inside `area` (moved left of its tick, right-aligned at
// `tickX - 3`, when it would be cut at the right edge) and overlaps none of `placed`.
bool placeBesideTick(RulerLabel label, double tickX, const QRectF& area,
                     std::vector<RulerLabel>& placed);

}  // namespace chaoreo
