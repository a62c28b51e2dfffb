#pragma once
// The vocabulary editor: one joint's states with a posture preview each, their labels and how
// often the corpus visits them. Rename (edit the label), delete, merge the selected states,
// and import / export the vocabulary JSON (docs/grammar.md). A learned model is immutable, so
// each edit retrains on the training clips with the edited vocabularies kept: the transition
// counts then match the new states, and the new model is one undoable command.

#include <QDockWidget>

#include "core/grammar/vocabulary_file.h"

class QComboBox;
class QTableWidget;

namespace chaoreo {

class Document;
class WorkflowController;

class VocabularyDock : public QDockWidget {
  Q_OBJECT

 public:
  VocabularyDock(Document* document, WorkflowController* controller, QWidget* parent = nullptr);

  QComboBox* jointBox() { return joint_; }
  QTableWidget* table() { return table_; }
  // The states' pictures: Small, Medium (the default) or Large; each is front and side views
  // of this many pixels (posture_thumbnail.h).
  QComboBox* pictureSizeBox() { return pictureSize_; }
  int pictureHeight() const;
  // The edits; each starts a retraining (false if it could not start or is not allowed).
  bool renameState(int state, const QString& label);
  bool deleteStates(std::vector<int> states);
  bool mergeStates(std::vector<int> states);  // into the first
  bool importVocabularies(const QString& path);
  void exportVocabularies(const QString& path) const;  // throws FileError

 private:
  void fillJoints();
  void showJoint();
  std::vector<int> selectedStates() const;
  QString jointName() const;

  Document* document_;
  WorkflowController* controller_;
  QComboBox* joint_;
  QComboBox* pictureSize_;
  QTableWidget* table_;
  bool filling_ = false;
};

}  // namespace chaoreo
