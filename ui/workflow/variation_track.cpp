#include "ui/workflow/variation_track.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "ui/document/document.h"

namespace chaoreo {
namespace {
constexpr int kMargin = 8;
constexpr double kPickPixels = 5.0;
constexpr double kMinFillPixels = 8.0;
}  // namespace

VariationTrack::VariationTrack(Document* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setMinimumHeight(56);
  setMouseTracking(false);
  auto refresh = [this] { update(); };
  connect(document_, &Document::activeVariationChanged, this, refresh);
  connect(document_, &Document::variationChanged, this, refresh);
  connect(document_, &Document::selectionChanged, this, refresh);
  connect(document_, &Document::previewChanged, this, refresh);
}

void VariationTrack::setCurrentFrame(int frame) {
  frame_ = frame;
  update();
}

int VariationTrack::frameCount() const {
  const int active = document_->activeVariation();
  return active < 0 ? 0 : static_cast<int>(document_->variation(active).variation.order.size());
}

double VariationTrack::xOfFrame(int frame) const {
  const int n = std::max(1, frameCount());
  return kMargin + (width() - 2.0 * kMargin) * frame / n;
}

int VariationTrack::transitionNear(double x) const {
  const int active = document_->activeVariation();
  if (active < 0) return -1;
  int best = -1;
  double bestDistance = kPickPixels;
  for (const ProjectTransition& t : document_->variation(active).variation.transitions) {
    const double d = std::abs(xOfFrame(t.index) - x);
    if (d <= bestDistance) {
      bestDistance = d;
      best = t.index;
    }
  }
  return best;
}

QColor VariationTrack::scoreColour(double score, double threshold) {
  // 0 .. threshold: green to amber; threshold .. 3 threshold: amber to red.
  const double t = std::clamp(score / std::max(threshold, 1e-9), 0.0, 3.0);
  if (t <= 1.0) return QColor::fromHsvF(0.33 - 0.22 * t, 0.85, 0.9);
  return QColor::fromHsvF(std::max(0.0, 0.11 - 0.055 * (t - 1.0)), 0.9, 0.95);
}

void VariationTrack::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().color(QPalette::Base));
  const int active = document_->activeVariation();
  if (active < 0) {
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(rect(), Qt::AlignCenter, tr("No variation yet: train a grammar, then Generate."));
    return;
  }
  const ProjectVariation& v = document_->variation(active).variation;
  const int n = static_cast<int>(v.order.size());
  const QRectF bar(kMargin, 18, width() - 2.0 * kMargin, height() - 30);

  // Runs of consecutive source frames, alternating shades so every run is visible.
  const std::vector<ConsecutiveRun> runs = consecutiveRuns(v.order);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const QRectF run(xOfFrame(runs[r].begin), bar.top(),
                     xOfFrame(runs[r].end) - xOfFrame(runs[r].begin), bar.height());
    p.fillRect(run, r % 2 == 0 ? QColor(70, 82, 104) : QColor(86, 100, 126));
  }
  // Accepted fills: their own segments.
  // A fill of a dozen frames in a long take is under a pixel: drawn at least kMinFillPixels wide.
  auto segment = [&](const ProjectFill& f) {
    const double x0 = xOfFrame(f.begin), x1 = xOfFrame(f.end);
    const double w = std::max(x1 - x0, kMinFillPixels);
    return QRectF((x0 + x1 - w) / 2, bar.top() + 3, w, bar.height() - 6);
  };
  for (const ProjectFill& preview : document_->previews()) {
    const QRectF seg = segment(preview);
    p.setPen(QPen(QColor(255, 255, 255), 1, Qt::DashLine));
    p.setBrush(QBrush(QColor(200, 200, 255, 160), Qt::BDiagPattern));
    p.drawRect(seg);
  }
  // Transitions: ticks coloured by score; selected ones get a white ring above.
  const auto& selected = document_->selectedTransitions();
  for (const ProjectTransition& t : v.transitions) {
    const double x = xOfFrame(t.index);
    const bool filled = overlapsFill(v, t.index, t.index + 1);
    QColor c = scoreColour(t.score, v.parameters.jarringThreshold);
    if (filled) c = QColor(150, 150, 150);
    p.setPen(QPen(c, t.jarring ? 3.0 : 2.0));
    p.drawLine(QPointF(x, bar.top() - 2), QPointF(x, bar.bottom() + 2));
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawEllipse(QPointF(x, bar.top() - 8), t.jarring ? 4.5 : 3.0, t.jarring ? 4.5 : 3.0);
    if (std::binary_search(selected.begin(), selected.end(), t.index)) {
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(Qt::white, 2));
      p.drawEllipse(QPointF(x, bar.top() - 8), 7, 7);
    }
  }
  // Accepted fills: their own segments, over the ticks they replaced.
  for (const ProjectFill& f : v.fills) {
    const QRectF seg = segment(f);
    p.setPen(QPen(QColor(120, 230, 220), 1));
    p.setBrush(QColor(40, 170, 160));
    p.drawRoundedRect(seg, 3, 3);
  }
  // Playhead.
  const double x = xOfFrame(std::clamp(frame_, 0, n));
  p.setPen(QPen(QColor(255, 210, 80), 2));
  p.drawLine(QPointF(x, 2), QPointF(x, height() - 2));
  // Legend.
  p.setPen(palette().color(QPalette::Text));
  int jarring = 0;
  for (const ProjectTransition& t : v.transitions) jarring += t.jarring ? 1 : 0;
  p.drawText(QRectF(kMargin, height() - 13, width() - 2 * kMargin, 13), Qt::AlignLeft,
             tr("%1: %2 transitions, %3 jarring, %4 smoothed, %5 selected")
                 .arg(QString::fromStdString(v.name))
                 .arg(v.transitions.size())
                 .arg(jarring)
                 .arg(v.fills.size())
                 .arg(selected.size()));
}

void VariationTrack::mousePressEvent(QMouseEvent* event) {
  const int hit = transitionNear(event->position().x());
  if (hit < 0) {
    const int n = frameCount();
    if (n > 0) {
      const double f = (event->position().x() - kMargin) / (width() - 2.0 * kMargin) * n;
      emit frameRequested(std::clamp(static_cast<int>(std::floor(f)), 0, n - 1));
    }
    if (!(event->modifiers() & Qt::ShiftModifier)) document_->setSelectedTransitions({});
    return;
  }
  std::vector<int> selection = document_->selectedTransitions();
  if (event->modifiers() & Qt::ShiftModifier) {
    auto it = std::find(selection.begin(), selection.end(), hit);
    if (it == selection.end()) {
      selection.push_back(hit);
    } else {
      selection.erase(it);
    }
  } else {
    selection = {hit};
  }
  document_->setSelectedTransitions(std::move(selection));
  emit frameRequested(hit);
}

}  // namespace chaoreo
