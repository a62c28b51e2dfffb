#pragma once
// The inspector dock: facts about the shown clip, the picked joint, and the display options
// of the viewer (onion skins, trail, layout).

#include <QDockWidget>

#include "render/joint_picking.h"
#include "ui/document/document.h"
#include "ui/viewer/viewer_widget.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QToolButton;

namespace chaoreo {

class DancerRow;

class InspectorDock : public QDockWidget {
  Q_OBJECT

 public:
  InspectorDock(Document* document, ViewerWidget* viewer, QWidget* parent = nullptr);

  QSpinBox* onionCountBox() { return onionCount_; }
  // The shown clip's capture rate (a variation's: its source clip's), and the button that
  // goes back to the file header's rate.
  QDoubleSpinBox* captureRateBox() { return captureRate_; }
  QToolButton* headerRateButton() { return headerRate_; }
  DancerRow* dancerRow() { return dancer_; }

 private:
  void showClip();
  // The capture clip whose rate the box edits: the shown one, or the shown variation's source.
  int rateClip() const;
  void editCaptureRate(double framesPerSecond);
  void showSelection();
  void showOptions(const ViewOptions& options);
  void applyOptions();

  Document* document_;
  ViewerWidget* viewer_;
  QLabel* clipName_;
  DancerRow* dancer_;
  QLabel* clipFile_;
  QLabel* clipTiming_;
  QDoubleSpinBox* captureRate_;
  QToolButton* headerRate_;
  QLabel* clipSkeleton_;
  QLabel* clipWarnings_;
  QLabel* jointName_;
  QLabel* jointDetail_;
  QCheckBox* onion_;
  QSpinBox* onionCount_;
  QSpinBox* onionStep_;
  QCheckBox* trail_;
  QCheckBox* follow_;
  QCheckBox* sideBySide_;
  QCheckBox* grid_;
  QCheckBox* shadows_;
};

}  // namespace chaoreo
