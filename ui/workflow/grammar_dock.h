#pragma once
// The grammar dock: the trained model's per-joint statistics (states, p95 and max
// quantisation error, samples, transitions), with the train / load / save buttons above.

#include <QDockWidget>

class QLabel;
class QTableWidget;

namespace chaoreo {

class WorkflowController;

class GrammarDock : public QDockWidget {
  Q_OBJECT

 public:
  GrammarDock(WorkflowController* controller, QWidget* parent = nullptr);

  QTableWidget* table() { return table_; }
  QLabel* summary() { return summary_; }

 private:
  void showModel();

  WorkflowController* controller_;
  QLabel* summary_;
  QTableWidget* table_;
};

}  // namespace chaoreo
