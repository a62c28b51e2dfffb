#pragma once
// The transition graph dock: a joint chooser above the TransitionGraphView; during playback
// (or scrubbing) the shown clip's state of that joint is lit.

#include <QDockWidget>

class QComboBox;

namespace chaoreo {

class EditorDocument;
class TransitionGraphView;
class WorkflowSession;

class TransitionGraphDock : public QDockWidget {
  Q_OBJECT

 public:
  TransitionGraphDock(WorkflowSession* session, EditorDocument* document,
                      QWidget* parent = nullptr);

  TransitionGraphView* view() { return view_; }
  QComboBox* jointBox() { return joint_; }
  // Shows the joint named `name` if the model has it.
  void showJoint(const QString& name);

 private:
  void fillJoints();
  void showGraph();
  void showCurrentState();

  WorkflowSession* session_;
  EditorDocument* document_;
  QComboBox* joint_;
  TransitionGraphView* view_;
};

}  // namespace chaoreo
