#pragma once
// One long job (training, smoothing) run off the GUI thread with QtConcurrent: a modal
// progress dialog shows its progress and its Cancel button sets the job's cancel flag; the
// job sees it through Progress::check(). finished() arrives on the GUI thread.

#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "core/util/progress.h"

class QProgressDialog;
class QWidget;

namespace chaoreo {

class BackgroundTask : public QObject {
  Q_OBJECT

 public:
  // `work` runs on a pool thread; it reports through the Progress it is given and may throw
  // (Cancelled when cancelled, anything else is an error shown as the exception's text).
  using Work = std::function<void(const Progress&)>;

  BackgroundTask(QWidget* dialogParent, QString title, Work work);
  ~BackgroundTask() override;

  void start();
  void cancel();
  bool isRunning() const { return running_; }
  // Runs the event loop until finished() was emitted (scripted runs and tests).
  void waitUntilDone();

 signals:
  // cancelled: the user stopped it; error: non-empty when the job threw.
  void finished(bool cancelled, const QString& error);
  void progressed(double fraction, const QString& stage);

 private:
  QWidget* dialogParent_;
  QString title_;
  Work work_;
  QProgressDialog* dialog_ = nullptr;
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
  bool running_ = false;
};

}  // namespace chaoreo
