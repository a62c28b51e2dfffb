#include "ui/app/demo_tour.h"

#include <QFileInfo>
#include <QTimer>
#include <QUndoStack>

#include "ui/document/async_clip_loader.h"
#include "ui/document/document.h"
#include "ui/workflow/background_task.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

DemoTour::DemoTour(DemoFiles files, Document* document, AsyncClipLoader* loader,
                   WorkflowController* workflow, QObject* parent)
    : QObject(parent),
      files_(std::move(files)),
      document_(document),
      loader_(loader),
      workflow_(workflow) {}

void DemoTour::start() {
  clock_.start();
  lastLap_ = 0;
  connect(loader_, &AsyncClipLoader::finished, this, &DemoTour::onFilesRead,
          Qt::SingleShotConnection);
  if (!loader_->isBusy()) {
    // The loader did not take the batch (nothing to read): there is nothing to wait for.
    QTimer::singleShot(0, this, &DemoTour::onFilesRead);
  }
}

qint64 DemoTour::lap() {
  const qint64 now = clock_.elapsed();
  const qint64 step = now - lastLap_;
  lastLap_ = now;
  return step;
}

void DemoTour::onFilesRead() {
  if (done_) return;
  timings_.openMs = lap();
  // The dance trains the grammar; the extras (another genre, other skeletons) stay in the
  // corpus browser, unticked, for the user to look at.
  const QString dance = QFileInfo(files_.dance).canonicalFilePath();
  int danceClip = -1;
  for (int i = 0; i < document_->clipCount(); ++i) {
    const LoadedClip& clip = document_->clip(i);
    const bool isDance =
        !dance.isEmpty() && clip.clip &&
        QFileInfo(QString::fromStdString(clip.clip->sourcePath)).canonicalFilePath() == dance;
    if (isDance && danceClip < 0) {
      danceClip = i;
    } else {
      document_->setTraining(i, false);
    }
  }
  if (danceClip < 0) {
    return finish(false, files_.dance.isEmpty()
                             ? tr("Demo: the bundled dance is not installed; the extras are "
                                  "open, mark clips as training corpus to train on them")
                             : tr("Demo: the dance %1 could not be read").arg(files_.dance));
  }
  document_->setActiveClip(danceClip);
  emit statusMessage(tr("Demo: training a grammar on the salsa take…"));
  connect(
      workflow_, &WorkflowController::trainingFinished, this,
      [this](bool ok) {
        // Queued: the training job is still reporting; generating replaces it.
        QTimer::singleShot(0, this, [this, ok] { onTrained(ok); });
      },
      Qt::SingleShotConnection);
  if (!workflow_->startTraining()) {
    disconnect(workflow_, &WorkflowController::trainingFinished, this, nullptr);
    finish(false, tr("Demo: training could not start"));
  }
}

void DemoTour::onTrained(bool ok) {
  timings_.trainMs = lap();
  if (!ok || !document_->model()) return finish(false, tr("Demo: the grammar was not trained"));
  emit statusMessage(tr("Demo: generating a variation…"));
  if (!workflow_->generateVariation() || !workflow_->runningTask()) {
    return finish(false, tr("Demo: the variation could not start"));
  }
  connect(workflow_->runningTask(), &BackgroundTask::finished, this,
          [this](bool cancelled, const QString& error) {
            QTimer::singleShot(0, this,
                               [this, cancelled, error] { onGenerated(cancelled, error); });
          });
}

void DemoTour::onGenerated(bool cancelled, const QString& error) {
  timings_.generateMs = lap();
  const int variation = document_->activeVariation();
  if (cancelled || !error.isEmpty() || variation < 0) {
    return finish(false, tr("Demo: the variation was not made"));
  }
  document_->selectJarring();
  const int jarring = static_cast<int>(document_->selectedTransitions().size());
  // What the demo made is the demo's, not the user's work: closing it asks nothing.
  document_->undoStack()->setClean();
  timings_.totalMs = clock_.elapsed();
  finish(true, tr("Demo ready in %1 s: a grammar trained on the salsa take, %2 with %n "
                  "jarring transition(s) selected: press Smooth Selected.",
                  nullptr, jarring)
                   .arg(static_cast<double>(timings_.totalMs) / 1000.0, 0, 'f', 1)
                   .arg(QString::fromStdString(document_->variation(variation).variation.name)));
}

void DemoTour::finish(bool ready, const QString& message) {
  done_ = true;
  ready_ = ready;
  message_ = message;
  emit statusMessage(message);
  emit finished(ready, message);
}

}  // namespace chaoreo
