// runModalJob (ui/document/modal_job.h), what Save and Open Project wait in: the work runs on
// another thread while the GUI thread's timers keep firing (the window paints), what the work
// throws comes back to the caller, and the dialog's Cancel stops the work. With
// CHAOREO_SCREENSHOT_DIR set, the dialog over its window is saved there as modal-job.png.

#include "ui/document/modal_job.h"

#include <QDir>
#include <QProgressDialog>
#include <QPushButton>
#include <QScreen>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <stdexcept>

#include "tests/ui/gui_test_main.h"

using namespace chaoreo;

class ModalJobTest : public QObject {
  Q_OBJECT

 private slots:
  void runsOffTheGuiThreadWhileTimersTick() {
    QWidget window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    int ticks = 0;
    QTimer timer;
    connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
    timer.start(5);
    QThread* workThread = nullptr;
    runModalJob(&window, {"Working"}, [&workThread](const Progress&) {
      workThread = QThread::currentThread();
      QThread::msleep(300);
    });
    timer.stop();
    QVERIFY(workThread != nullptr);
    QVERIFY(workThread != window.thread());
    // 60 ticks if the GUI thread never waited; a blocked one gets none until the work is done.
    QVERIFY2(ticks >= 10, qPrintable(QString::number(ticks)));
  }

  void rethrowsWhatTheWorkThrew() {
    try {
      runModalJob(nullptr, {"Failing"},
                  [](const Progress&) { throw std::runtime_error("disk full at /tmp/x"); });
      QFAIL("nothing thrown");
    } catch (const std::runtime_error& e) {
      QCOMPARE(QString(e.what()), QString("disk full at /tmp/x"));
    }
  }

  void cancelStopsTheWork() {
    QWidget window;
    window.resize(640, 400);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString shots = qEnvironmentVariable("CHAOREO_SCREENSHOT_DIR");
    bool dialogSeen = false;
    QTimer poll;
    connect(&poll, &QTimer::timeout, [&] {
      auto* dialog = window.findChild<QProgressDialog*>("ModalJobProgress");
      if (!dialog || !dialog->isVisible() || dialog->value() < 0) return;
      poll.stop();
      dialogSeen = true;
      if (!shots.isEmpty()) {
        QTest::qWait(100);  // the label and bar painted
        window.screen()->grabWindow(0).save(QDir(shots).filePath("modal-job.png"));
      }
      auto* cancel = dialog->findChild<QPushButton*>();
      QVERIFY(cancel);
      QTest::mouseClick(cancel, Qt::LeftButton);
    });
    poll.start(20);
    int rounds = 0;
    bool cancelled = false;
    try {
      runModalJob(&window, {"Opening two-takes.chaoreo", /*cancellable=*/true, 100},
                  [&rounds](const Progress& progress) {
                    for (;; ++rounds) {
                      progress.check();
                      progress.report(0.4, "Reading 61_01_scaled");
                      QThread::msleep(5);
                      if (rounds > 6000) throw std::runtime_error("never cancelled");
                    }
                  });
    } catch (const Cancelled&) {
      cancelled = true;
    }
    QVERIFY(dialogSeen);
    QVERIFY(cancelled);
    QVERIFY(rounds > 0);
  }
};

CHAOREO_GUI_TEST_MAIN(ModalJobTest)
#include "modal_job_test.moc"
