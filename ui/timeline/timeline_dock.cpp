#include "ui/timeline/timeline_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLayout>
#include <QMainWindow>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/audio/steady_beats.h"
#include "ui/app/dock_body.h"
#include "ui/timeline/steady_tempo_edit.h"

namespace chaoreo {
namespace {

QToolButton* buttonFor(QAction* action, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setDefaultAction(action);
  button->setAutoRaise(true);
  button->setIconSize(QSize(20, 20));
  return button;
}

}  // namespace

TimelineDock::TimelineDock(Document* document, PlaybackController* playback,
                           const EditorActions& actions, QWidget* parent)
    : QDockWidget(tr("Timeline"), parent), document_(document), playback_(playback) {
  QVBoxLayout* column = makeDockBody(this, "TimelineDock", QMargins(6, 4, 6, 6));
  QWidget* body = column->parentWidget();
  body_ = body;
  column->setSpacing(4);

  auto* bar = new QHBoxLayout;
  bar->setSpacing(2);
  for (QAction* action : {actions.goToStart, actions.stepBackward, actions.playPause,
                          actions.stepForward, actions.goToEnd, actions.loop}) {
    bar->addWidget(buttonFor(action, body));
  }
  bar->addSpacing(12);

  frame_ = new QSpinBox(body);
  frame_->setPrefix(tr("Frame "));
  frame_->setAccelerated(true);
  frame_->setKeyboardTracking(false);
  frame_->setToolTip(tr("Current frame"));
  frame_->setObjectName("FrameField");
  bar->addWidget(frame_);
  time_ = new QLabel(body);
  time_->setMinimumWidth(150);
  time_->setObjectName("TimeReadout");
  bar->addWidget(time_);
  bar->addSpacing(12);

  bar->addWidget(new QLabel(tr("Speed"), body));
  speed_ = new QComboBox(body);
  for (double s : {0.25, 0.5, 0.75, 1.0, 1.5, 2.0}) speed_->addItem(QString("%1×").arg(s), s);
  speed_->setCurrentIndex(speed_->findData(1.0));
  speed_->setToolTip(tr("Playback speed, relative to the clip's own frame rate"));
  bar->addWidget(speed_);
  bar->addSpacing(12);

  counts_ = new QCheckBox(tr("8-count"), body);
  counts_->setToolTip(tr("Show dance counts (eights) under the ruler, starting at the in point"));
  bar->addWidget(counts_);
  tempo_ = new QDoubleSpinBox(body);
  tempo_->setRange(40, 240);
  tempo_->setDecimals(0);
  tempo_->setSuffix(tr(" bpm"));
  tempo_->setValue(120);
  tempo_->setToolTip(
      tr("Tempo of the counts, in beats per minute. With a sound track: typing one replaces "
         "its beats by a steady grid at that tempo, keeping the \"1\""));
  tempo_->setKeyboardTracking(false);  // a typed tempo applies when typed, not per digit
  tempo_->setObjectName("TempoField");
  bar->addWidget(tempo_);
  tap_ = new QToolButton(body);
  tap_->setText(tr("Tap"));
  tap_->setObjectName("TapTempo");
  tap_->setToolTip(tr("Tap the beat, four times or more, to set the tempo"));
  bar->addWidget(tap_);
  bar->addSpacing(12);
  bar->addWidget(buttonFor(actions.addMarker, body));
  bar->addWidget(buttonFor(actions.setInPoint, body));
  bar->addWidget(buttonFor(actions.setOutPoint, body));
  bar->addStretch(1);
  column->addLayout(bar);

  ruler_ = new TimelineRuler(document_, body);
  ruler_->setFixedHeight(ruler_->minimumSizeHint().height());
  column->addWidget(ruler_);

  connect(frame_, &QSpinBox::valueChanged, document_, &Document::setCurrentFrame);
  // A typed frame is a jump, not a stay in the field: after Enter, Left/Right step frames
  // again (inside the field they would move its text cursor). Focus goes to the 3D view.
  connect(frame_, &QSpinBox::editingFinished, this, [this] {
    if (!frame_->hasFocus()) return;
    auto* window = qobject_cast<QMainWindow*>(parentWidget());
    if (window && window->centralWidget()) {
      window->centralWidget()->setFocus(Qt::OtherFocusReason);
    } else {
      frame_->clearFocus();
    }
  });
  connect(document_, &Document::currentFrameChanged, this, &TimelineDock::showFrame);
  connect(document_, &Document::activeClipChanged, this, [this] {
    QSignalBlocker block(frame_);
    frame_->setRange(0, std::max(document_->frameCount() - 1, 0));
    showFrame(document_->currentFrame());
  });
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this](int index) { playback_->setSpeed(speed_->itemData(index).toDouble()); });
  connect(playback_, &PlaybackController::speedChanged, this, [this](double s) {
    const int index = speed_->findData(s);
    if (index >= 0) speed_->setCurrentIndex(index);
  });
  connect(counts_, &QCheckBox::toggled, ruler_, &TimelineRuler::setShowCounts);
  // With a sound track the counts are its beats: the typed tempo does not apply.
  auto enableTempo = [this] {
    tempo_->setEnabled(counts_->isChecked() || document_->soundTrack());
  };
  connect(counts_, &QCheckBox::toggled, this, enableTempo);
  connect(document_, &Document::soundTrackChanged, this, [this, enableTempo] {
    if (const SoundTrack* track = document_->soundTrack(); track && track->saved.tempoBpm > 0) {
      QSignalBlocker block(tempo_);
      tempo_->setValue(track->saved.tempoBpm);
    }
    enableTempo();
    QTimer::singleShot(0, this, &TimelineDock::fitContent);  // after the ruler took its height
  });
  connect(tempo_, &QDoubleSpinBox::valueChanged, this, [this](double bpm) {
    if (document_->soundTrack()) {
      setSteadyTempo(document_, bpm, "typed");
    } else {
      ruler_->setTempo(bpm);
    }
  });
  connect(tap_, &QToolButton::clicked, this, &TimelineDock::tap);
  tapsEnded_.setSingleShot(true);
  tapsEnded_.setInterval(1500);
  connect(&tapsEnded_, &QTimer::timeout, this, [this] {
    const double bpm = tappedTempo(taps_);
    taps_.clear();
    if (bpm > 0.0 && document_->soundTrack()) setSteadyTempo(document_, bpm, "tapped");
  });
  connect(ruler_, &TimelineRuler::countsChanged, this, [this](bool shown, double bpm) {
    QSignalBlocker blockCounts(counts_);
    QSignalBlocker blockTempo(tempo_);
    counts_->setChecked(shown);
    if (!document_->soundTrack()) tempo_->setValue(bpm);
    tempo_->setEnabled(shown || document_->soundTrack());
  });
  tempo_->setEnabled(false);
  showFrame(0);
}

void TimelineDock::tap() {
  if (!tapClock_.isValid()) tapClock_.start();
  taps_.push_back(static_cast<double>(tapClock_.nsecsElapsed()) * 1e-9);
  const double bpm = tappedTempo(taps_);
  if (bpm > 0.0) {
    QSignalBlocker block(tempo_);
    tempo_->setValue(bpm);
    if (!document_->soundTrack()) ruler_->setTempo(bpm);
  }
  tapsEnded_.start();
}

void TimelineDock::fitContent() {
  auto* window = qobject_cast<QMainWindow*>(parentWidget());
  auto* scroll = qobject_cast<QScrollArea*>(widget());
  if (!window || !scroll || isFloating() || !isVisible()) return;
  body_->layout()->activate();
  const int missing = body_->sizeHint().height() - scroll->viewport()->height();
  if (missing > 0) window->resizeDocks({this}, {height() + missing}, Qt::Vertical);
}

void TimelineDock::showFrame(int frame) {
  QSignalBlocker block(frame_);
  frame_->setValue(frame);
  const double fps = 1.0 / document_->frameTime();
  time_->setText(document_->frameCount() == 0
                     ? tr("no clip")
                     : tr("%1 s / %2 s  @ %3 fps")
                           .arg(frame * document_->frameTime(), 0, 'f', 2)
                           .arg((document_->frameCount() - 1) * document_->frameTime(), 0, 'f', 2)
                           .arg(fps, 0, 'f', fps == std::floor(fps) ? 0 : 1));
}

}  // namespace chaoreo
