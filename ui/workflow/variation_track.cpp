#include "ui/workflow/variation_track.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "ui/document/document.h"
#include "ui/timeline/timeline_ruler.h"

namespace chaoreo {
namespace {
constexpr int kMargin = 14;  // the ruler's own margin, used when no ruler is above
constexpr double kPickPixels = 5.0;
constexpr double kMinFillPixels = 8.0;

const ProjectTransition* transitionAt(const ProjectVariation& v, int index) {
  for (const ProjectTransition& t : v.transitions) {
    if (t.index == index) return &t;
  }
  return nullptr;
}

QString swatch(const QColor& colour, const QString& text) {
  return QString("<span style=\"color:%1\">&#9632;</span>&nbsp;%2").arg(colour.name(), text);
}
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

void VariationTrack::setRuler(TimelineRuler* ruler) {
  if (ruler_) ruler_->removeEventFilter(this);
  ruler_ = ruler;
  if (ruler_) ruler_->installEventFilter(this);
  update();
}

bool VariationTrack::eventFilter(QObject* watched, QEvent* event) {
  // The ruler moved, grew or was hidden: the ticks follow it.
  if (watched == ruler_ && (event->type() == QEvent::Resize || event->type() == QEvent::Move ||
                            event->type() == QEvent::Show || event->type() == QEvent::Hide)) {
    update();
  }
  return QWidget::eventFilter(watched, event);
}

int VariationTrack::frameCount() const {
  const int active = document_->activeVariation();
  return active < 0 ? 0 : static_cast<int>(document_->variation(active).variation.order.size());
}

std::pair<double, double> VariationTrack::frameSpan() const {
  const std::pair<double, double> own(kMargin, width() - static_cast<double>(kMargin));
  if (!ruler_ || !ruler_->isVisible() || ruler_->window() != window()) return own;
  // The ruler's first and last frame, wherever its dock puts it relative to this one.
  const int rulerLast = std::max(document_->frameCount() - 1, 1);
  const double left = mapFromGlobal(ruler_->mapToGlobal(QPointF(ruler_->xForFrame(0), 0.0))).x();
  const double right =
      mapFromGlobal(ruler_->mapToGlobal(QPointF(ruler_->xForFrame(rulerLast), 0.0))).x();
  // A ruler beside the track, or much narrower than it, is not above it: own margins then.
  if (left < 0.0 || right > width() + 0.5 || right - left < width() / 2.0) return own;
  return {left, right};
}

double VariationTrack::xOfFrame(int frame) const {
  // As the ruler maps its frames: the first at `left`, the last at `right`.
  const auto [left, right] = frameSpan();
  const int last = std::max(1, frameCount() - 1);
  return left + (right - left) * frame / last;
}

int VariationTrack::frameAtX(double x) const {
  const auto [left, right] = frameSpan();
  const int last = std::max(0, frameCount() - 1);
  const double f = (x - left) / std::max(right - left, 1.0) * std::max(last, 1);
  return std::clamp(static_cast<int>(std::lround(f)), 0, last);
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

QString VariationTrack::transitionToolTip(int index) const {
  const int active = document_->activeVariation();
  if (active < 0) return {};
  const ProjectVariation& v = document_->variation(active).variation;
  const ProjectTransition* t = transitionAt(v, index);
  if (!t) return {};
  const double threshold = v.parameters.jarringThreshold;
  const QString verdict = t->jarring ? tr("jarring ≥ %1").arg(threshold, 0, 'f', 2)
                                     : tr("mild < %1").arg(threshold, 0, 'f', 2);
  const bool previewed = std::any_of(
      document_->previews().begin(), document_->previews().end(), [&](const ProjectFill& f) {
        return f.begin <= t->index && t->index < std::max(f.end, f.begin + 1);
      });
  const QString state = overlapsFill(v, t->index, t->index + 1) ? tr("smoothed")
                        : previewed                             ? tr("fill previewed")
                                                                : tr("unsmoothed");
  QString text = tr("Transition %1→%2 · jump %3 (%4) · %5\nplays source frame %6, then %7")
                     .arg(t->index - 1)
                     .arg(t->index)
                     .arg(t->score, 0, 'f', 2)
                     .arg(verdict, state)
                     .arg(t->from)
                     .arg(t->to);
  const QString failure = document_->smoothingFailure(t->index);
  if (!failure.isEmpty()) text += tr("\nnot smoothed: %1").arg(failure);
  return text;
}

QColor VariationTrack::smoothedColour() {
  return {150, 150, 150};
}
QColor VariationTrack::fillColour() {
  return {40, 170, 160};
}
QColor VariationTrack::previewColour() {
  return {200, 200, 255};
}

QString VariationTrack::legendText(double threshold) {
  return QStringList{
      swatch(scoreColour(0.0, threshold), tr("mild")),
      swatch(scoreColour(threshold, threshold), tr("jarring ≥ %1").arg(threshold, 0, 'f', 2)),
      swatch(scoreColour(3.0 * threshold, threshold), tr("≥ %1").arg(3.0 * threshold, 0, 'f', 2)),
      swatch(smoothedColour(), tr("smoothed")),
      swatch(fillColour(), tr("accepted fill")),
      swatch(previewColour(), tr("preview"))}
      .join("&nbsp;&nbsp; ");
}

bool VariationTrack::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const int hit = transitionNear(help->pos().x());
    const QString text =
        hit >= 0 ? transitionToolTip(hit)
        : document_->activeVariation() >= 0
            ? tr("Frame %1. Click a tick to select its transition, Shift-click to add one; "
                 "click elsewhere to move the playhead.")
                  .arg(frameAtX(help->pos().x()))
            : QString();
    if (text.isEmpty()) {
      QToolTip::hideText();
      event->ignore();
    } else {
      QToolTip::showText(help->globalPos(), text, this);
    }
    return true;
  }
  return QWidget::event(event);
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
  const auto [left, right] = frameSpan();
  const int textHeight = fontMetrics().height();  // the summary line under the bar
  const QRectF bar(left, 18, right - left, height() - 20 - textHeight);
  p.setClipRect(QRectF(left - 1, 0, right - left + 2, height()));  // the runs end a frame on

  // Runs of consecutive source frames, alternating shades so every run is visible.
  const std::vector<FrameSpan> runs = consecutiveRuns(v.order);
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
    QColor hatch = previewColour();
    hatch.setAlpha(160);
    p.setBrush(QBrush(hatch, Qt::BDiagPattern));
    p.drawRect(seg);
  }
  // Transitions: ticks coloured by score; selected ones get a white ring above.
  const auto& selected = document_->selectedTransitions();
  for (const ProjectTransition& t : v.transitions) {
    const double x = xOfFrame(t.index);
    const bool filled = overlapsFill(v, t.index, t.index + 1);
    QColor c = scoreColour(t.score, v.parameters.jarringThreshold);
    if (filled) c = smoothedColour();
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
    p.setBrush(fillColour());
    p.drawRoundedRect(seg, 3, 3);
  }
  // Playhead.
  const double x = xOfFrame(std::clamp(frame_, 0, n));
  p.setPen(QPen(QColor(255, 210, 80), 2));
  p.drawLine(QPointF(x, 2), QPointF(x, height() - 2));
  // Summary (the colours' legend is beside the track, in its dock).
  p.setClipping(false);
  p.setPen(palette().color(QPalette::Text));
  int jarring = 0;
  for (const ProjectTransition& t : v.transitions) jarring += t.jarring ? 1 : 0;
  p.drawText(QRectF(left, height() - textHeight, width() - left, textHeight), Qt::AlignLeft,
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
    if (frameCount() > 0) emit frameRequested(frameAtX(event->position().x()));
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
