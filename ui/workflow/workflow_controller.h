#pragma once
// The variation workflow's steps, run on the Document: train the grammar on the clips marked
// as training corpus (off the GUI thread, with progress and cancel), save/load the model,
// generate a variation, select transitions, smooth them (off the GUI thread), preview the
// fills, accept or reject them; and the active variation shown as a derived clip of the
// document with the original beside it. It holds no state of the document's: a job's result
// is applied as a command on the document's undo stack. What it keeps is the running job and
// its actions (menus, toolbar).

#include <QAction>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "core/grammar/training_job.h"
#include "core/project/project.h"
#include "ui/document/document.h"
#include "ui/workflow/workflow_actions.h"

class QWidget;

namespace chaoreo {

class BackgroundTask;

class WorkflowController : public QObject {
  Q_OBJECT

 public:
  // `window` parents the dialogs (progress, errors, file choosers).
  WorkflowController(Document* document, QWidget* window);
  ~WorkflowController() override;

  Document* document() const { return document_; }
  const WorkflowActions& actions() const { return actions_; }

  // --- training ---
  // Starts training in the background; false (after telling the user why) if it cannot start.
  bool startTraining();
  // Retrains on the training clips keeping `vocabularies` (an edited vocabulary, or one
  // imported from JSON) instead of learning them; the new model is one undoable command
  // named `what`.
  bool startRetraining(VocabularySet vocabularies, const QString& what);
  // Throws FileError; the document's model path becomes `path`.
  void saveModelTo(const QString& path);
  // Pushes the loaded model; throws FileError or std::invalid_argument (wrong skeleton).
  void loadModelFrom(const QString& path);

  // --- variations ---
  // The clip a new variation is made from: the active one, or the shown variation's source.
  int variationSourceClip() const;
  // Computes the variation of the source clip with the document's variation parameters in
  // the background and pushes the command when it is done; false if it cannot start or the
  // user cancelled. When the shown variation has accepted fills, asks first whether to replace
  // it (fills and all) or keep it and add the new one beside it. Bad parameters are reported
  // when the job ends.
  bool generateVariation();

  // --- smoothing ---
  // Searches a fill for every selected transition (not already filled) in the background;
  // the fills found become the previews. False if nothing to smooth.
  bool startSmoothing();
  // Accepts every preview that fits as one undoable command; returns how many.
  int acceptPreviews();
  void rejectPreviews();

  // The running job (training or smoothing), or null.
  BackgroundTask* runningTask() const { return task_.get(); }
  void waitForTask();

  // Show the output frame whose posture is nearest source frame `sourceFrame` (a cell click).
  void showSourcePosture(int sourceFrame);

 signals:
  void trainingFinished(bool ok, const QString& message);
  void smoothingFinished(int found, int failed);
  void statusMessage(const QString& message);

 private:
  bool runTraining(TrainingOptions options, const QString& commandText);
  void createActions();
  void updateActions();
  void report(const QString& title, const QString& message);

  // Set while acceptPreviews clears the previews it is about to accept: the variation changes
  // and is shown right after, so showing it without them first would be a wasted copy of the
  // whole clip (30-45 ms of frozen window for two takes).
  bool accepting_ = false;
  Document* document_;
  QWidget* window_;
  WorkflowActions actions_;
  std::unique_ptr<BackgroundTask> task_;
};

}  // namespace chaoreo
