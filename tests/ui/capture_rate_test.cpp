// Issue 18 item 4: a clip's capture rate can be corrected when its header is wrong (the CMU
// salsa headers say 120 fps for a 60 fps capture). Set in the Inspector, one undo step; the
// duration, the clocks, the 8-count ruler, playback and export follow; the project keeps it.

#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "core/io/bvh_import.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/document/project_session.h"
#include "ui/export/export_dialog.h"
#include "ui/export/export_flow.h"
#include "ui/inspector/inspector_dock.h"
#include "ui/main_window.h"
#include "ui/playback/playback_clock.h"
#include "ui/playback/playback_controller.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/timeline/timeline_ruler.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

QString salsaClip() {
  return testing::salsaTake("60_01_scaled.bvh");
}

// What a user does: click into the box, select its text, type, press Enter.
void typeInto(QDoubleSpinBox* box, const QString& text) {
  box->setFocus();
  QLineEdit* edit = box->findChild<QLineEdit*>();
  edit->selectAll();
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Return);
}

// A clock the test sets by hand: playback shows the frame at the dance time it says.
class HandClock final : public PlaybackClock {
 public:
  void start(double seconds, double) override { seconds_ = seconds; }
  void stop() override {}
  double seconds() const override { return seconds_; }
  double seconds_ = 0.0;
};

// Whether the ruler draws a count "1" (its orange downbeat line) within 2 px of `frame`.
bool downbeatNear(TimelineRuler& ruler, int frame) {
  const QImage image = ruler.grab().toImage();
  const int y = ruler.countRowY();
  const double at = ruler.xForFrame(frame) * image.devicePixelRatio();
  for (int x = std::max(0, static_cast<int>(at) - 2);
       x <= std::min(image.width() - 1, static_cast<int>(at) + 2); ++x) {
    const QColor c = image.pixelColor(x, y);
    // Orange, however antialiasing blends it into the dark row.
    if (c.red() > 100 && c.red() > c.green() + 40 && c.green() > c.blue() + 20) return true;
  }
  return false;
}

QString readout(MainWindow& window) {
  return window.timeline()->findChild<QLabel*>("TimeReadout")->text();
}

}  // namespace

class CaptureRateTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void captureRateOverridesTheHeader() {
    QTemporaryDir folder;
    const QString project = folder.filePath("salsa.chaoreo");
    {
      MainWindow window(MainWindow::Options{.useSettings = false});
      window.show();
      QVERIFY(openAndWait(window, {salsaClip()}));
      Document* document = window.document();
      const int frames = document->frameCount();
      QCOMPARE(std::lround(1.0 / document->frameTime()), 120L);  // what the header says
      QVERIFY(window.workflow()->generateVariation());           // made at the header's rate
      window.workflow()->waitForTask();
      document->setActiveClip(0);
      QDoubleSpinBox* rate = window.inspector()->captureRateBox();
      QCOMPARE(rate->value(), 120.0);
      QVERIFY(!window.inspector()->headerRateButton()->isEnabled());
      const int steps = document->undoStack()->count();

      window.timeline()->ruler()->setShowCounts(true);
      QCOMPARE(window.timeline()->ruler()->tempo(), 120.0);
      QVERIFY(downbeatNear(*window.timeline()->ruler(), 480));
      QVERIFY(!downbeatNear(*window.timeline()->ruler(), 240));

      typeInto(rate, "60");
      QCOMPARE(document->undoStack()->count(), steps + 1);
      QCOMPARE(document->captureRateOverride(0), 60.0);
      QCOMPARE(document->frameTime(), 1.0 / 60.0);
      QCOMPARE(document->frameCount(), frames);
      QVERIFY2(readout(window).contains(QString::number((frames - 1) / 60.0, 'f', 2) + " s"),
               qPrintable(readout(window)));
      QVERIFY2(readout(window).contains(QRegularExpression("@ 60(\\.0)? fps")),
               qPrintable(readout(window)));
      QVERIFY(window.inspector()->headerRateButton()->isEnabled());
      // The 8-count ruler at 120 bpm: a bar is 4 s, so its second count "1" is drawn at
      // frame 240 at 60 fps (at 480 at the header's 120).
      TimelineRuler* ruler = window.timeline()->ruler();
      QVERIFY(downbeatNear(*ruler, 240));
      QVERIFY(!downbeatNear(*ruler, 120));
      // Playback: one second of dance time is 60 frames.
      HandClock clock;
      PlaybackController* playback = window.playback();
      playback->setClock(&clock);
      document->setCurrentFrame(0);
      playback->play();
      clock.seconds_ = 1.0;
      playback->advance();
      QCOMPARE(document->currentFrame(), 60);
      playback->pause();
      playback->setClock(nullptr);
      // The variation made from it plays at its rate too.
      QCOMPARE(document->playedVariation(0)->motion.frameTime(), 1.0 / 60.0);

      // Export writes the corrected rate into the BVH.
      const QString bvh = folder.filePath("salsa-60.bvh");
      bool dialogShown = false;
      QTimer::singleShot(0, [bvh, &dialogShown] {
        auto* dialog = qobject_cast<ExportDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        dialogShown = true;
        dialog->setPath(bvh);
        dialog->accept();
      });
      QString exportStatus;
      exportFromDocument(&window, *document, false,
                         [&exportStatus](const QString& message, int) { exportStatus = message; });
      QVERIFY(dialogShown);
      QTRY_VERIFY_WITH_TIMEOUT(!exportStatus.isEmpty(), 30000);  // the export's outcome
      QVERIFY2(QFileInfo::exists(bvh), qPrintable(exportStatus));
      const Clip exported = loadBvh(bvh.toStdString());
      QVERIFY(std::abs(exported.motion.frameTime() - 1.0 / 60.0) < 1e-6);
      QCOMPARE(exported.motion.frameCount(), frames);

      // One undo step back to the header's rate, and redo again.
      document->undoStack()->undo();
      QCOMPARE(document->frameTime(), 1.0 / document->headerFramesPerSecond(0));
      QCOMPARE(rate->value(), 120.0);
      QCOMPARE(document->playedVariation(0)->motion.frameTime(),
               1.0 / document->headerFramesPerSecond(0));
      document->undoStack()->redo();
      QCOMPARE(document->frameTime(), 1.0 / 60.0);
      QVERIFY(window.project()->save(project));
    }
    // Reopened, the clip still plays at 60, its variation too; "Header" goes back to 120.
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(openAndWait(window, {project}));
    Document* document = window.document();
    QCOMPARE(document->clipCount() >= 1, true);
    QCOMPARE(document->captureRateOverride(0), 60.0);
    document->setActiveClip(0);
    QCOMPARE(document->frameTime(), 1.0 / 60.0);
    QCOMPARE(window.inspector()->captureRateBox()->value(), 60.0);
    QCOMPARE(document->playedVariation(0)->motion.frameTime(), 1.0 / 60.0);
    window.inspector()->headerRateButton()->click();
    QCOMPARE(document->captureRateOverride(0), 0.0);
    QCOMPARE(document->frameTime(), 1.0 / document->headerFramesPerSecond(0));
    QVERIFY(document->isModified());
  }
};

CHAOREO_GUI_TEST_MAIN(CaptureRateTest)
#include "capture_rate_test.moc"
