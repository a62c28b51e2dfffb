#pragma once
// The transition graph dock: a joint chooser and how many states to draw (the most visited)
// above the TransitionGraphView; during playback (or scrubbing) the shown clip's state of
// that joint is lit.

#include <QDockWidget>

class QComboBox;
class QSpinBox;

namespace chaoreo {

class Document;
class TransitionGraphView;

class TransitionGraphDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit TransitionGraphDock(Document* document, QWidget* parent = nullptr);

  TransitionGraphView* view() { return view_; }
  QComboBox* jointBox() { return joint_; }
  QSpinBox* shownStatesBox() { return shownStates_; }
  // Shows the joint named `name` if the model has it.
  void showJoint(const QString& name);

 private:
  void fillJoints();
  void showGraph();
  void showCurrentState();

  Document* document_;
  QComboBox* joint_;
  QSpinBox* shownStates_;
  TransitionGraphView* view_;
};

}  // namespace chaoreo
