#include "ui/document/modal_job.h"

#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>

namespace chaoreo {

void runModalJob(QWidget* dialogParent, const ModalJobOptions& options,
                 const std::function<void(const Progress&)>& work) {
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  std::unique_ptr<QProgressDialog> dialog;
  if (dialogParent) {
    dialog =
        std::make_unique<QProgressDialog>(options.label, QObject::tr("Cancel"), 0, 0, dialogParent);
    dialog->setObjectName("ModalJobProgress");
    dialog->setWindowTitle(options.label);
    dialog->setWindowModality(Qt::WindowModal);
    dialog->setAutoClose(false);
    dialog->setAutoReset(false);
    if (!options.cancellable) dialog->setCancelButton(nullptr);
    QObject::connect(dialog.get(), &QProgressDialog::canceled, [cancel] { cancel->store(true); });
    // QProgressDialog would show itself after its own delay; here the wait below decides.
    dialog->setMinimumDuration(std::numeric_limits<int>::max());
    dialog->hide();
  }

  // Progress is posted to this thread and kept; the dialog shows it once it is up (a modal
  // dialog's setValue processes every event, user input included, so it is not called while
  // input is held back). Posts still queued when this function returns die with `receiver`.
  struct Shown {
    double fraction = -1.0;
    QString stage;
  };
  Shown shown;
  const auto apply = [&shown, &dialog, &options] {
    if (!dialog || !dialog->isVisible()) return;
    if (!shown.stage.isEmpty()) dialog->setLabelText(options.label + "\n" + shown.stage);
    if (shown.fraction < 0.0) return;
    if (dialog->maximum() == 0) dialog->setRange(0, 1000);
    dialog->setValue(static_cast<int>(std::lround(std::clamp(shown.fraction, 0.0, 1.0) * 1000)));
  };
  QObject receiver;  // on this thread; outlives the work (destroyed after it ended)
  QObject* to = &receiver;
  Progress progress;
  progress.cancelRequested = cancel.get();
  progress.onProgress = [to, &shown, &apply](double fraction, std::string_view stage) {
    const QString name = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
    QMetaObject::invokeMethod(
        to,
        [&shown, &apply, fraction, name] {
          shown.fraction = fraction;
          if (!name.isEmpty()) shown.stage = name;
          apply();
        },
        Qt::QueuedConnection);
  };

  std::exception_ptr thrown;
  bool done = false;
  QEventLoop loop;
  QFutureWatcher<void> watcher;
  QObject::connect(&watcher, &QFutureWatcher<void>::finished, &loop, [&] {
    done = true;
    loop.quit();
  });
  watcher.setFuture(QtConcurrent::run([&work, &thrown, progress] {
    try {
      work(progress);
    } catch (...) {
      thrown = std::current_exception();
    }
  }));
  // First without user input (paints, timers and the work's messages only), then, if the work
  // is still running, with the dialog up and the window blocked by it.
  QTimer::singleShot(options.dialogDelayMs, &loop, &QEventLoop::quit);
  loop.exec(QEventLoop::ExcludeUserInputEvents);
  if (!done) {
    if (dialog) {
      dialog->show();
      apply();
    }
    loop.exec(dialog ? QEventLoop::AllEvents : QEventLoop::ExcludeUserInputEvents);
  }
  watcher.waitForFinished();  // `done` is set by then; this only makes the ordering plain
  if (thrown) std::rethrow_exception(thrown);
}

}  // namespace chaoreo
