#pragma once
// The grammar dock: the trained model's per-joint statistics (states, p95 and max
// quantisation error, samples, transitions), with the train / load / save buttons above.

#include <QDockWidget>

class QLabel;
class QTableWidget;

namespace chaoreo {

class Document;
class WorkflowController;

class GrammarDock : public QDockWidget {
  Q_OBJECT

 public:
  // The Train, Load and Save buttons are `controller`'s actions.
  GrammarDock(Document* document, WorkflowController* controller, QWidget* parent = nullptr);

  QTableWidget* table() { return table_; }
  QLabel* summary() { return summary_; }

 private:
  void showModel();
  // Sizes the number columns to their header lines and values (the joint takes the rest).
  void fitNumberColumns();

  Document* document_;
  QLabel* summary_;
  QTableWidget* table_;
};

}  // namespace chaoreo
