#pragma once
// The variation workflow in the editor: connects the WorkflowSession to the EditorDocument
// (source clips registered as they open, the active variation shown as a clip of its own with
// the original beside it), and runs the user's steps: train the grammar on the clips marked
// as training corpus (off the GUI thread, with progress and cancel), save/load the model,
// generate a variation, select transitions, smooth them (off the GUI thread), preview the
// fills, accept or reject them. Every edit is a command on the document's undo stack.

#include <QAction>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "core/grammar/training_job.h"
#include "core/project/project.h"
#include "ui/document/editor_document.h"
#include "ui/workflow/workflow_session.h"

class QWidget;

namespace chaoreo {

class BackgroundTask;

struct WorkflowActions {
  QAction* trainGrammar = nullptr;
  QAction* loadModel = nullptr;
  QAction* saveModel = nullptr;
  QAction* generateVariation = nullptr;
  QAction* selectJarring = nullptr;
  QAction* smooth = nullptr;
  QAction* acceptFills = nullptr;
  QAction* rejectFills = nullptr;
};

class WorkflowController : public QObject {
  Q_OBJECT

 public:
  // `window` parents the dialogs (progress, errors, file choosers).
  WorkflowController(EditorDocument* document, QWidget* window);
  ~WorkflowController() override;

  WorkflowSession* session() { return &session_; }
  const WorkflowActions& actions() const { return actions_; }

  // --- training ---
  // The clips training would use: marked, not derived, sharing the first marked clip's
  // skeleton (the active clip's when it is marked). `skipped` gets the names left out.
  std::vector<int> trainingClips(QStringList* skipped = nullptr) const;
  // Starts training in the background; false (after telling the user why) if it cannot start.
  bool startTraining();
  // Retrains on the training clips keeping `vocabularies` (an edited vocabulary, or one
  // imported from JSON) instead of learning them; the new model is one undoable command
  // named `what`.
  bool startRetraining(VocabularySet vocabularies, const QString& what);
  TrainingOptions& trainingOptions() { return trainingOptions_; }
  // Throws FileError.
  void saveModelTo(const QString& path);
  // Pushes the loaded model; throws FileError or std::invalid_argument (wrong skeleton).
  void loadModelFrom(const QString& path);
  // Where the model was last saved or loaded ("" for a model trained and not saved yet).
  QString modelPath() const { return modelPath_; }
  void setModelPath(const QString& path) { modelPath_ = path; }

  // --- variations ---
  // What the next Generate uses (the Variation panel shows and edits them).
  const VariationParameters& parameters() const { return parameters_; }
  // Sets them without an undo step (a command's redo/undo, or showing a variation's own).
  void setParameters(const VariationParameters& parameters);
  // The user's edit of one field, as an undo step; nothing if nothing changed.
  void editParameters(const VariationParameters& parameters, const QString& field);
  // The clip a new variation is made from: the active one, or the shown variation's source.
  int variationSourceClip() const;
  // Computes the variation of the source clip with `parameters()` and pushes the command.
  // False (after showing the error) when the parameters are bad.
  bool generateVariation();
  // The document clip that shows the active variation, -1 before the first one.
  int shownVariationClip() const { return shownClip_; }

  // --- smoothing ---
  // Searches a fill for every selected transition (not already filled) in the background;
  // the fills found become the previews. False if nothing to smooth.
  bool startSmoothing();
  // Accepts every preview, one undoable command each; returns how many.
  int acceptPreviews();
  void rejectPreviews();
  // The last smoothing's transitions that found no fill, with why.
  const QStringList& smoothingFailures() const { return smoothingFailures_; }

  // The running job (training or smoothing), or null.
  BackgroundTask* runningTask() const { return task_.get(); }
  void waitForTask();

  // Show the output frame whose posture is nearest source frame `sourceFrame` (a cell click).
  void showSourcePosture(int sourceFrame);

 signals:
  void trainingFinished(bool ok, const QString& message);
  void smoothingFinished(int found, int failed);
  void statusMessage(const QString& message);
  void parametersChanged();

 private:
  bool runTraining(TrainingOptions options, const QString& commandText);
  void createActions();
  void updateActions();
  void showVariation();
  void report(const QString& title, const QString& message);

  EditorDocument* document_;
  QWidget* window_;
  WorkflowSession session_;
  WorkflowActions actions_;
  TrainingOptions trainingOptions_;
  VariationParameters parameters_;
  QString modelPath_;
  int shownClip_ = -1;
  int variationsMade_ = 0;
  std::unique_ptr<BackgroundTask> task_;
  QStringList smoothingFailures_;
};

}  // namespace chaoreo
