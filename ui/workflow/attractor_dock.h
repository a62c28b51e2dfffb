#pragma once
// The attractor dock: the AttractorView with its plane (xy, xz, yz) and the 2D / 3D switch.
// The marker follows the document's current frame while the shown clip is the variation;
// clicking a cell shows the output frame that plays that cell's posture.

#include <QDockWidget>

class QComboBox;
class QCheckBox;

namespace chaoreo {

class AttractorView;
class Document;
class WorkflowController;

class AttractorDock : public QDockWidget {
  Q_OBJECT

 public:
  AttractorDock(Document* document, WorkflowController* controller, QWidget* parent = nullptr);

  AttractorView* view() { return view_; }
  QComboBox* planeBox() { return plane_; }

 private:
  AttractorView* view_;
  QComboBox* plane_;
  QCheckBox* threeD_;
};

}  // namespace chaoreo
