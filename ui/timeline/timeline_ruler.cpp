#include "ui/timeline/timeline_ruler.h"

#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ui/audio/missing_sound_track.h"
#include "ui/audio/scrub_player.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/commands/add_remove_marker_command.h"
#include "ui/commands/change_play_range_command.h"
#include "ui/commands/rename_marker_command.h"
#include "ui/commands/set_sound_track_timing_command.h"

namespace chaoreo {
namespace {

constexpr int kMargin = 14;            // the first and last frame sit this far from the edges
constexpr int kHandleRow = 12;         // top strip where the in/out handles are grabbed
constexpr int kCountRow = 20;          // height of the dance-count row
constexpr int kWaveRow = 40;           // height of the waveform, when there is a sound track
constexpr double kSnapSeconds = 0.25;  // a marker this close to a beat lands on it
const QColor kBackground(38, 40, 44);
const QColor kRangeFill(70, 110, 160, 70);
const QColor kTick(120, 124, 132);
const QColor kLabel(190, 194, 202);
const QColor kPlayhead(238, 92, 72);
const QColor kMarker(246, 196, 72);

// A step of 1, 2 or 5 × 10^k frames with labels at least `minPixels` apart.
int niceFrameStep(double pixelsPerFrame, double minPixels) {
  for (int power = 1; power < 1000000; power *= 10) {
    for (int m : {1, 2, 5}) {
      if (m * power * pixelsPerFrame >= minPixels) return m * power;
    }
  }
  return 1000000;
}

}  // namespace

TimelineRuler::TimelineRuler(Document* document, QWidget* parent)
    : QWidget(parent), document_(document), scrub_(new ScrubPlayer(document, this)) {
  setMouseTracking(false);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  auto repaint = [this] { update(); };
  connect(document_, &Document::currentFrameChanged, this, repaint);
  connect(document_, &Document::playRangeChanged, this, repaint);
  connect(document_, &Document::markersChanged, this, repaint);
  connect(document_, &Document::activeClipChanged, this, repaint);
  connect(document_, &Document::soundTrackChanged, this, [this] {
    // Music brings its counts: shown as soon as a track is there.
    if (document_->soundTrack()) setShowCounts(true);
    setFixedHeight(minimumSizeHint().height());
    update();
  });
  askMarkerName = [this](const QString& title, const QString& current) -> std::optional<QString> {
    bool ok = false;
    const QString name =
        QInputDialog::getText(this, title, tr("Marker name:"), QLineEdit::Normal, current, &ok);
    return ok ? std::optional<QString>(name) : std::nullopt;
  };
  askSoundTrackFile = [this](const QString& missing, const QString& folder) {
    return QFileDialog::getOpenFileName(this, tr("Where Is %1?").arg(QFileInfo(missing).fileName()),
                                        folder, SoundTrackLoader::fileFilter());
  };
  reportRelocation = [this](bool relocated, const QString& message) {
    if (!relocated || message.contains(tr(", but "))) {
      QMessageBox::warning(this, tr("Relocate Sound Track"), message);
    } else {
      QToolTip::showText(mapToGlobal(waveArea().center()), message, this);
    }
  };
  setToolTip(
      tr("Drag to scrub. Drag the triangles to set the in/out range.\n"
         "Double-click a marker to name it; right-click to add markers or set the range."));
}

QSize TimelineRuler::sizeHint() const {
  return {800, minimumSizeHint().height()};
}

QSize TimelineRuler::minimumSizeHint() const {
  return {200, kHandleRow + 46 + waveHeight() + (showCounts_ ? kCountRow : 0)};
}

int TimelineRuler::waveHeight() const {
  return document_->soundTrack() ? kWaveRow : 0;
}

TimelineScale TimelineRuler::scale() const {
  const double end = std::max(document_->frameCount() - 1, 1) * document_->frameTime();
  return {static_cast<double>(kMargin), (width() - 2.0 * kMargin) / end};
}

double TimelineRuler::xForBeat(int beat) const {
  const SoundTrack* track = document_->soundTrack();
  return track ? scale().xFor(track->beatGrid().danceTime(beat)) : 0.0;
}

int TimelineRuler::snappedFrame(int frame) const {
  const SoundTrack* track = document_->soundTrack();
  if (!snapToBeats_ || !track) return frame;
  const auto snapped =
      track->beatGrid().nearestBeatFrame(frame, document_->frameTime(), kSnapSeconds);
  if (!snapped || *snapped < 0 || *snapped >= document_->frameCount()) return frame;
  return *snapped;
}

void TimelineRuler::setShowCounts(bool show) {
  if (show == showCounts_) return;
  showCounts_ = show;
  updateGeometry();
  setFixedHeight(minimumSizeHint().height());
  update();
  emit countsChanged(showCounts_, tempo_);
}

void TimelineRuler::setTempo(double bpm) {
  bpm = std::clamp(bpm, 40.0, 240.0);
  if (bpm == tempo_) return;
  tempo_ = bpm;
  update();
  emit countsChanged(showCounts_, tempo_);
}

double TimelineRuler::xForFrame(int frame) const {
  const int last = std::max(document_->frameCount() - 1, 1);
  return kMargin + (width() - 2.0 * kMargin) * frame / last;
}

int TimelineRuler::frameAtX(double x) const {
  const int last = std::max(document_->frameCount() - 1, 0);
  const double span = std::max(width() - 2.0 * kMargin, 1.0);
  return std::clamp(static_cast<int>(std::lround((x - kMargin) / span * last)), 0, last);
}

void TimelineRuler::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), kBackground);
  if (document_->frameCount() == 0) {
    painter.setPen(kTick);
    painter.drawText(rect(), Qt::AlignCenter, tr("No clip open"));
    return;
  }
  painter.setRenderHint(QPainter::Antialiasing);
  const QRect ticks = tickArea();

  // The in/out range: shaded, with triangular handles in the top strip.
  const PlayRange range = document_->playRange();
  const double inX = xForFrame(range.in);
  const double outX = xForFrame(range.out);
  painter.fillRect(QRectF(inX, 0, outX - inX, height()), kRangeFill);
  painter.fillRect(QRectF(0, 0, inX, height()), QColor(0, 0, 0, 60));
  painter.fillRect(QRectF(outX, 0, width() - outX, height()), QColor(0, 0, 0, 60));
  for (double x : {inX, outX}) {
    QPainterPath handle;
    const double dir = x == inX ? 1.0 : -1.0;
    handle.moveTo(x, 0);
    handle.lineTo(x + dir * 9, 0);
    handle.lineTo(x, kHandleRow);
    handle.closeSubpath();
    painter.fillPath(handle, QColor(110, 160, 230));
    painter.setPen(QColor(110, 160, 230));
    painter.drawLine(QPointF(x, 0), QPointF(x, height()));
  }

  const QFontMetrics metrics(font());
  const QRectF tab = playheadTab(metrics);
  paintTicks(painter, ticks, tab);
  if (const SoundTrack* track = document_->soundTrack()) {
    const bool missing = !track->waveform && !std::filesystem::is_regular_file(track->saved.path);
    const QString note =
        missing
            ? tr("%1 is missing: counts kept, no sound. Double-click to find it.")
                  .arg(QString::fromStdString(track->saved.path.string()))
            : tr("reading %1…").arg(QString::fromStdString(track->saved.path.filename().string()));
    paintWaveform(painter, waveArea(), track->waveform.get(), track->beatGrid(), scale(),
                  (document_->frameCount() - 1) * document_->frameTime(), note);
  }
  if (showCounts_) paintCounts(painter, QRect(0, height() - kCountRow, width(), kCountRow));
  paintMarkers(painter, ticks);

  // Playhead with its frame number in a tab.
  const double x = xForFrame(document_->currentFrame());
  painter.setPen(QPen(kPlayhead, 2));
  painter.drawLine(QPointF(x, kHandleRow), QPointF(x, height()));
  const QString label = QString::number(document_->currentFrame());
  QPainterPath tabPath;
  tabPath.addRoundedRect(tab, 3, 3);
  painter.fillPath(tabPath, kPlayhead);
  painter.setPen(Qt::white);
  painter.drawText(tab, Qt::AlignCenter, label);
}

QRectF TimelineRuler::playheadTab(const QFontMetrics& metrics) const {
  const double x = xForFrame(document_->currentFrame());
  const double textWidth = metrics.horizontalAdvance(QString::number(document_->currentFrame()));
  QRectF tab(x - textWidth / 2.0 - 5, kHandleRow, textWidth + 10, metrics.height() + 2);
  tab.moveLeft(std::clamp(tab.left(), 0.0, std::max(width() - tab.width(), 0.0)));
  return tab;
}

QRect TimelineRuler::tickArea() const {
  const int countHeight = showCounts_ ? kCountRow : 0;
  return QRect(0, kHandleRow, width(), height() - kHandleRow - countHeight - waveHeight());
}

int TimelineRuler::labelStep() const {
  const double pixelsPerFrame =
      (width() - 2.0 * kMargin) / std::max(document_->frameCount() - 1, 1);
  return niceFrameStep(pixelsPerFrame, QFontMetrics(font()).horizontalAdvance("00000") + 24);
}

std::vector<RulerLabel> TimelineRuler::frameLabels() const {
  const QFontMetrics metrics(font());
  const QRect area = tickArea();
  const QRectF row(0, area.top(), width(), area.height());
  const int step = labelStep();
  const double frameTime = document_->frameTime();
  // Frame number above, time below it in a dimmer tone; a label that would be cut at the
  // right edge goes left of its tick, or is left out if that covers its neighbour.
  std::vector<RulerLabel> numbers, times;
  for (int f = 0; f < document_->frameCount(); f += step) {
    const double x = xForFrame(f);
    const QString number = QString::number(f);
    placeBesideTick({number, QRectF(x + 3, area.top() + 4, metrics.horizontalAdvance(number),
                                    metrics.height())},
                    x, row, numbers);
    const QString time = QString::number(f * frameTime, 'f', f * frameTime < 10 ? 2 : 1) + " s";
    placeBesideTick({time, QRectF(x + 3, area.top() + 4 + metrics.height(),
                                  metrics.horizontalAdvance(time), metrics.height())},
                    x, row, times);
  }
  numbers.insert(numbers.end(), times.begin(), times.end());
  return numbers;
}

void TimelineRuler::paintTicks(QPainter& painter, const QRect& area, const QRectF& playheadTab) {
  const int frames = document_->frameCount();
  const double pixelsPerFrame = (width() - 2.0 * kMargin) / std::max(frames - 1, 1);
  const QFontMetrics metrics(font());
  const int step = labelStep();
  const int minorStep = std::max(1, niceFrameStep(pixelsPerFrame, 7));
  const int baseline = area.bottom();
  for (int f = 0; f < frames; f += minorStep) {
    const double x = xForFrame(f);
    const bool major = f % step == 0;
    painter.setPen(major ? kLabel : kTick);
    painter.drawLine(QPointF(x, baseline - (major ? 14 : 6)), QPointF(x, baseline));
  }
  const double numberTop = area.top() + 4;
  for (const RulerLabel& label : frameLabels()) {
    const bool number = label.box.top() == numberTop;
    // The playhead's tab shows its own number: a frame number under it is left out.
    if (number && label.box.intersects(playheadTab.adjusted(-2, 0, 2, 0))) continue;
    painter.setPen(number ? kLabel : kTick);
    painter.drawText(QPointF(label.box.left(), label.box.top() + metrics.ascent()), label.text);
  }
  painter.setPen(kTick);
  painter.drawLine(QPointF(0, baseline), QPointF(width(), baseline));
}

std::vector<CountTick> TimelineRuler::countTicks() const {
  if (const SoundTrack* track = document_->soundTrack(); track && !track->saved.beats.empty()) {
    return beatCountTicks(track->beatGrid(), scale(),
                          (document_->frameCount() - 1) * document_->frameTime());
  }
  // Without music: counts at the typed tempo from the in point.
  std::vector<CountTick> ticks;
  const double beatSeconds = 60.0 / tempo_;
  const double originSeconds = document_->playRange().in * document_->frameTime();
  const double endSeconds = (document_->frameCount() - 1) * document_->frameTime();
  for (int beat = 0;; ++beat) {
    const double seconds = originSeconds + beat * beatSeconds;
    if (seconds > endSeconds + 1e-9) break;
    ticks.push_back({scale().xFor(seconds), beat % 8 + 1, beat / 8 + 1});
  }
  return ticks;
}

std::vector<RulerLabel> TimelineRuler::countLabels() const {
  if (!showCounts_ || document_->frameCount() == 0) return {};
  return placeCountLabels(countTicks(), QFontMetrics(font()),
                          QRectF(0, height() - kCountRow, width(), kCountRow));
}

void TimelineRuler::paintCounts(QPainter& painter, const QRect& area) {
  paintCountRow(painter, area, countTicks(), countLabels());
}

QRectF TimelineRuler::markerFlag(int position) const {
  const TimelineMarker& marker = document_->markers().at(static_cast<std::size_t>(position));
  const QFontMetrics metrics(font());
  const double top = tickArea().top() + metrics.height() * 2 + 6;
  return {xForFrame(marker.frame), top, metrics.horizontalAdvance(marker.label) + 10.0,
          metrics.height() + 2.0};
}

void TimelineRuler::paintMarkers(QPainter& painter, const QRect& area) {
  const auto& markers = document_->markers();
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const QRectF flag = markerFlag(static_cast<int>(i));
    painter.setPen(QPen(kMarker, 1.5));
    painter.drawLine(QPointF(flag.left(), flag.top()), QPointF(flag.left(), area.bottom()));
    QPainterPath path;
    path.addRoundedRect(flag, 2, 2);
    painter.fillPath(path, kMarker);
    painter.setPen(QColor(30, 30, 30));
    painter.drawText(flag, Qt::AlignCenter, markers[i].label);
  }
}

int TimelineRuler::markerNear(double x) const {
  const auto& markers = document_->markers();
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (std::abs(xForFrame(markers[i].frame) - x) <= 5) return static_cast<int>(i);
  }
  return -1;
}

int TimelineRuler::markerAt(QPointF point) const {
  // The last drawn flag is on top: searched first.
  for (int i = static_cast<int>(document_->markers().size()) - 1; i >= 0; --i) {
    if (markerFlag(i).adjusted(-3, 0, 0, 0).contains(point)) return i;
  }
  return markerNear(point.x());
}

void TimelineRuler::renameMarker(int position) {
  if (position < 0 || position >= static_cast<int>(document_->markers().size())) return;
  const QString current = document_->markers()[static_cast<std::size_t>(position)].label;
  const std::optional<QString> name =
      askMarkerName ? askMarkerName(tr("Rename Marker"), current) : std::nullopt;
  if (!name) return;
  const QString trimmed = name->trimmed();
  // An empty name would leave a flag with nothing to read: kept as it was.
  if (trimmed.isEmpty() || trimmed == current) return;
  document_->undoStack()->push(new RenameMarkerCommand(document_, position, trimmed));
}

void TimelineRuler::dragRangeTo(double x, bool open) {
  PlayRange range = document_->playRange();
  const int frame = frameAtX(x);
  if (drag_ == Drag::InPoint) range.in = std::min(frame, range.out);
  if (drag_ == Drag::OutPoint) range.out = std::max(frame, range.in);
  document_->undoStack()->push(new ChangePlayRangeCommand(document_, range, open));
}

void TimelineRuler::dragCountOneTo(double x, bool open) {
  const SoundTrack* track = document_->soundTrack();
  if (!track || grabbedBeat_ < 0 || grabbedBeat_ >= static_cast<int>(track->saved.beats.size()))
    return;
  // The grabbed beat lands on the frame under the mouse: the music slides, the dance stays.
  const double danceSeconds = frameAtX(x) * document_->frameTime();
  const double offset = track->saved.beats[static_cast<std::size_t>(grabbedBeat_)] - danceSeconds;
  document_->undoStack()->push(
      new SetSoundTrackTimingCommand(document_, offset, track->saved.oneBeat, open));
}

void TimelineRuler::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || document_->frameCount() == 0) return;
  const double x = event->position().x();
  const PlayRange range = document_->playRange();
  const SoundTrack* track = document_->soundTrack();
  if (track && showCounts_ && event->position().y() >= height() - kCountRow &&
      (grabbedBeat_ = countOneNear(track->beatGrid(), scale(), x, 6.0)) >= 0) {
    drag_ = Drag::CountOne;
  } else if (event->position().y() <= kHandleRow + 2 && std::abs(x - xForFrame(range.in)) <= 10) {
    drag_ = Drag::InPoint;
  } else if (event->position().y() <= kHandleRow + 2 && std::abs(x - xForFrame(range.out)) <= 10) {
    drag_ = Drag::OutPoint;
  } else {
    drag_ = Drag::Scrub;
    document_->setCurrentFrame(frameAtX(x));
    scrub_->beginDrag();
    scrub_->dragTo(document_->currentFrame());
  }
}

void TimelineRuler::mouseMoveEvent(QMouseEvent* event) {
  const double x = event->position().x();
  if (drag_ == Drag::Scrub) {
    document_->setCurrentFrame(frameAtX(x));
    scrub_->dragTo(document_->currentFrame());
  }
  if (drag_ == Drag::InPoint || drag_ == Drag::OutPoint) dragRangeTo(x, true);
  if (drag_ == Drag::CountOne) dragCountOneTo(x, true);
}

void TimelineRuler::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::InPoint || drag_ == Drag::OutPoint) dragRangeTo(event->position().x(), false);
  if (drag_ == Drag::CountOne) dragCountOneTo(event->position().x(), false);
  if (drag_ == Drag::Scrub) scrub_->endDrag();
  drag_ = Drag::None;
  grabbedBeat_ = -1;
}

void TimelineRuler::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (const int marker = markerAt(event->position()); marker >= 0) {
    renameMarker(marker);
  } else if (waveArea().contains(event->position().toPoint()) &&
             missingSoundTrackFile(*document_)) {
    findMissingSoundTrack();
  }
}

QRect TimelineRuler::waveArea() const {
  return QRect(0, tickArea().bottom() + 1, width(), waveHeight());
}

void TimelineRuler::findMissingSoundTrack() {
  const auto missing = missingSoundTrackFile(*document_);
  if (!missing || !askSoundTrackFile) return;
  const QString path =
      askSoundTrackFile(QString::fromStdString(missing->string()), searchFolderFor(*missing));
  if (path.isEmpty()) return;
  const SoundTrackRelocation result = relocateSoundTrackFile(*document_, path);
  if (reportRelocation) reportRelocation(result.relocated, result.message);
}

void TimelineRuler::contextMenuEvent(QContextMenuEvent* event) {
  if (document_->frameCount() == 0) return;
  const int frame = frameAtX(event->pos().x());
  const int marker = markerAt(event->pos());
  const int snapped = snappedFrame(frame);
  QMenu menu(this);
  menu.addAction(tr("Add Marker at Frame %1…").arg(snapped), this, [this, snapped] {
    const std::optional<QString> label =
        askMarkerName ? askMarkerName(tr("Add Marker"), tr("Marker")) : std::nullopt;
    if (label && !label->trimmed().isEmpty()) {
      document_->undoStack()->push(
          new AddRemoveMarkerCommand(document_, {snapped, label->trimmed()}));
    }
  });
  if (marker >= 0) {
    menu.addAction(tr("Rename Marker \"%1\"…")
                       .arg(document_->markers()[static_cast<std::size_t>(marker)].label),
                   this, [this, marker] { renameMarker(marker); });
    menu.addAction(tr("Remove Marker \"%1\"")
                       .arg(document_->markers()[static_cast<std::size_t>(marker)].label),
                   this, [this, marker] {
                     document_->undoStack()->push(new AddRemoveMarkerCommand(document_, marker));
                   });
  }
  menu.addSeparator();
  const PlayRange range = document_->playRange();
  menu.addAction(tr("Set In Point Here"), this, [this, snapped, range] {
    document_->undoStack()->push(
        new ChangePlayRangeCommand(document_, {snapped, std::max(snapped, range.out)}));
  });
  menu.addAction(tr("Set Out Point Here"), this, [this, snapped, range] {
    document_->undoStack()->push(
        new ChangePlayRangeCommand(document_, {std::min(snapped, range.in), snapped}));
  });
  menu.addAction(tr("Clear In/Out Range"), this, [this] {
    document_->undoStack()->push(
        new ChangePlayRangeCommand(document_, {0, std::max(document_->frameCount() - 1, 0)}));
  });
  if (const SoundTrack* track = document_->soundTrack()) {
    menu.addSeparator();
    if (const auto missing = missingSoundTrackFile(*document_)) {
      menu.addAction(tr("Find Missing Sound Track \"%1\"…")
                         .arg(QString::fromStdString(missing->filename().string())),
                     this, [this] { findMissingSoundTrack(); });
    }
    const BeatGrid grid = track->beatGrid();
    if (const auto beat = grid.nearestBeat(frame * document_->frameTime(), 1.0)) {
      menu.addAction(tr("Make This Beat the \"1\""), this, [this, beat, grid] {
        document_->undoStack()->push(
            new SetSoundTrackTimingCommand(document_, grid.offsetSeconds, *beat));
      });
    }
    QAction* snap =
        menu.addAction(tr("Snap Markers to Beats"), this, [this](bool on) { snapToBeats_ = on; });
    snap->setCheckable(true);
    snap->setChecked(snapToBeats_);
  }
  menu.exec(event->globalPos());
}

}  // namespace chaoreo
