#pragma once
// The timeline dock: transport buttons, speed, frame and time readouts, the dance-count
// switch and tempo, above the ruler.

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>
#include <vector>

#include "ui/app/editor_actions.h"
#include "ui/document/document.h"
#include "ui/playback/playback_controller.h"
#include "ui/timeline/timeline_ruler.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QCheckBox;
class QToolButton;

namespace chaoreo {

class TimelineDock : public QDockWidget {
  Q_OBJECT

 public:
  TimelineDock(Document* document, PlaybackController* playback, const EditorActions& actions,
               QWidget* parent = nullptr);

  TimelineRuler* ruler() { return ruler_; }
  QComboBox* speedBox() { return speed_; }

 private:
  void showFrame(int frame);
  // Grows the dock (inside its main window) when the ruler grew taller than the dock shows:
  // a sound track adds the waveform and count rows, which a scrolled-away dock would hide.
  void fitContent();
  // One tap of the Tap button: the tempo of the taps so far (4 or more) shows in the tempo
  // field; with a sound track it is applied once the taps stop (one undo step).
  void tap();

  Document* document_;
  PlaybackController* playback_;
  QWidget* body_;
  TimelineRuler* ruler_;
  QSpinBox* frame_;
  QLabel* time_;
  QComboBox* speed_;
  QCheckBox* counts_;
  QDoubleSpinBox* tempo_;
  QToolButton* tap_;
  QElapsedTimer tapClock_;
  std::vector<double> taps_;
  QTimer tapsEnded_;
};

}  // namespace chaoreo
