#pragma once
// The timeline dock: transport buttons, speed, frame and time readouts, the dance-count
// switch and tempo, above the ruler.

#include <QDockWidget>

#include "ui/app/editor_actions.h"
#include "ui/document/document.h"
#include "ui/playback/playback_controller.h"
#include "ui/timeline/timeline_ruler.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QCheckBox;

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

  Document* document_;
  PlaybackController* playback_;
  TimelineRuler* ruler_;
  QSpinBox* frame_;
  QLabel* time_;
  QComboBox* speed_;
  QCheckBox* counts_;
  QDoubleSpinBox* tempo_;
};

}  // namespace chaoreo
