#include "ui/workflow/background_task.h"

#include <QCoreApplication>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>

namespace chaoreo {
namespace {
struct Outcome {
  bool cancelled = false;
  QString error;
};
}  // namespace

BackgroundTask::BackgroundTask(QWidget* dialogParent, QString title, Work work)
    : dialogParent_(dialogParent), title_(std::move(title)), work_(std::move(work)) {}

BackgroundTask::~BackgroundTask() {
  // The job holds only copies (the flag is shared), but wait so it never outlives the inputs
  // its closure refers to.
  cancel();
  waitUntilDone();
}

void BackgroundTask::start() {
  if (running_) return;
  running_ = true;
  cancel_->store(false);
  dialog_ = new QProgressDialog(title_, tr("Cancel"), 0, 1000, dialogParent_);
  dialog_->setObjectName("BackgroundTaskProgress");
  dialog_->setWindowTitle(title_);
  dialog_->setWindowModality(Qt::WindowModal);
  dialog_->setMinimumDuration(300);  // quick jobs finish without a flashing dialog
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  dialog_->setValue(0);
  connect(dialog_, &QProgressDialog::canceled, this, &BackgroundTask::cancel);

  // Progress is posted to this object's (GUI) thread. The task outlives the job (its
  // destructor waits), and events posted to a deleted object are dropped.
  BackgroundTask* self = this;
  Progress progress;
  progress.cancelRequested = cancel_.get();
  progress.onProgress = [self](double fraction, std::string_view stage) {
    const QString name = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
    QMetaObject::invokeMethod(
        self, [self, fraction, name] { emit self->progressed(fraction, name); },
        Qt::QueuedConnection);
  };
  connect(this, &BackgroundTask::progressed, dialog_,
          [this](double fraction, const QString& stage) {
            if (!dialog_) return;
            if (!stage.isEmpty()) dialog_->setLabelText(QString("%1 (%2)").arg(title_, stage));
            // Last: a modal dialog's setValue processes events, and the job may finish in there.
            dialog_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 999)));
          });

  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher] {
    const Outcome outcome = watcher->result();
    watcher->deleteLater();
    running_ = false;
    if (dialog_) {
      dialog_->close();
      dialog_->deleteLater();
      dialog_ = nullptr;
    }
    emit finished(outcome.cancelled, outcome.error);
  });
  std::shared_ptr<std::atomic<bool>> flag = cancel_;  // kept alive by the job
  watcher->setFuture(QtConcurrent::run([work = work_, progress, flag]() -> Outcome {
    try {
      work(progress);
      return {};
    } catch (const Cancelled&) {
      return {true, {}};
    } catch (const std::exception& error) {
      return {false, QString::fromStdString(error.what())};
    }
  }));
}

void BackgroundTask::cancel() {
  cancel_->store(true);
}

void BackgroundTask::waitUntilDone() {
  while (running_) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(2);
  }
}

}  // namespace chaoreo
