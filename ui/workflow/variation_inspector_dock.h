#pragma once
// The variation inspector: the chaotic system and its parameters a, b, c, the initial
// condition, the perturbation that makes the variation, the posture mapping and the length;
// "Generate" makes a variation with them (undoable). Selecting a variation shows its own.
// Every edit of a field is an undo step (EditVariationParametersCommand).

#include <QDockWidget>
#include <array>

#include "core/project/project.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace chaoreo {

class Document;
class WorkflowController;

class VariationInspectorDock : public QDockWidget {
  Q_OBJECT

 public:
  VariationInspectorDock(Document* document, WorkflowController* controller,
                         QWidget* parent = nullptr);

  // Shows `parameters` in the boxes without making an edit.
  void showParameters(const VariationParameters& parameters);
  QDoubleSpinBox* perturbationBox(int axis) {
    return perturbation_[static_cast<std::size_t>(axis)];
  }
  QDoubleSpinBox* jarringThresholdBox() { return threshold_; }
  QComboBox* shownVariationBox() { return shown_; }

 private:
  void showActiveVariation();

  Document* document_;
  WorkflowController* controller_;
  QComboBox* shown_;
  QComboBox* system_;
  std::array<QDoubleSpinBox*, 3> abc_{};
  std::array<QDoubleSpinBox*, 3> initial_{};
  std::array<QDoubleSpinBox*, 3> perturbation_{};
  QComboBox* mapping_;
  QSpinBox* length_;
  QDoubleSpinBox* threshold_;
  QLabel* facts_;
  bool showing_ = false;
  int gesture_ = 0;  // edits in one gesture merge into one undo step
};

}  // namespace chaoreo
