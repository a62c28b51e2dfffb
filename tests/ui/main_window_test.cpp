// The editor as a user meets it: open a file, scrub, drop files, settings, bad files.
#include "ui/main_window.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <glm/geometric.hpp>

#include "core/io/bvh_import.h"
#include "core/io/export_clip.h"
#include "core/motion/forward_kinematics.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/inspector/inspector_dock.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/viewer/scene_builder.h"
#include "ui/viewer/viewer_widget.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

QString salsaPath() {
  return testing::salsaTake("60_10_scaled.bvh");
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT

 private:
  testing::ScratchSettings settingsDir_{"main_window_test"};

 private slots:
  void initTestCase() { QVERIFY(settingsDir_.isValid()); }

  void loadScrubAndSeeTheModelsPosture() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(showEditor(window));
    QVERIFY(openAndWait(window, {salsaPath()}));
    QCOMPARE(window.document()->clipCount(), 1);
    const Clip& clip = *window.document()->activeClip()->clip;
    QCOMPARE(window.document()->frameCount(), 1197);

    // Drag the timeline ruler from the start to frame ~700, as a user scrubs.
    TimelineRuler* ruler = window.timeline()->ruler();
    const int y = ruler->height() - 8;
    QTest::mousePress(ruler, Qt::LeftButton, {}, QPoint(static_cast<int>(ruler->xForFrame(10)), y));
    for (int f : {100, 300, 500, 700}) {
      QTest::mouseMove(ruler, QPoint(static_cast<int>(ruler->xForFrame(f)), y));
    }
    QTest::mouseRelease(ruler, Qt::LeftButton, {},
                        QPoint(static_cast<int>(ruler->xForFrame(700)), y));
    const int frame = window.document()->currentFrame();
    QVERIFY2(std::abs(frame - 700) <= 1, qPrintable(QString("scrubbed to %1").arg(frame)));

    QVERIFY(viewerPainted(window));
    const RenderScene& drawn = window.viewer()->lastDrawnScene();
    QCOMPARE(drawn.characters.size(), std::size_t{1});
    const WorldPose model =
        forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, frame));
    const WorldPose first = forwardKinematics(clip.skeleton, clip.motion.posture(clip.skeleton, 0));
    float movedFromFirst = 0.0f;
    for (std::size_t j = 0; j < model.jointPositions.size(); ++j) {
      const glm::vec3 expected(model.jointPositions[j].cast<float>().x(),
                               model.jointPositions[j].cast<float>().y(),
                               model.jointPositions[j].cast<float>().z());
      QVERIFY(glm::length(drawn.characters[0].pose.joints[j] - expected) < 1e-5f);
      movedFromFirst =
          std::max(movedFromFirst,
                   static_cast<float>((model.jointPositions[j] - first.jointPositions[j]).norm()));
    }
    QVERIFY(movedFromFirst > 0.05f);  // frame 700 really is another posture than frame 0

    // And it is on screen: the pixel where the chest projects has the character's colour.
    const int chest = *clip.skeleton.findJoint("chest");
    const glm::vec3 at = window.viewer()->camera().project(
        drawn.characters[0].pose.joints[static_cast<std::size_t>(chest)],
        {window.viewer()->width(), window.viewer()->height()});
    const QImage image = window.viewer()->grabFramebuffer();
    bool coloured = false;
    for (int dy = -3; dy <= 3 && !coloured; ++dy) {
      for (int dx = -3; dx <= 3 && !coloured; ++dx) {
        const QColor c = image.pixelColor(static_cast<int>(at.x) + dx, static_cast<int>(at.y) + dy);
        coloured = c.red() > c.blue() + 40;  // the orange body, not the grey stage
      }
    }
    QVERIFY2(coloured, "the chest is not drawn where the model puts it");
  }

  void keyboardStepsFrames() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));  // shortcuts go to the active window
    QVERIFY(openAndWait(window, {salsaPath()}));
    window.document()->setCurrentFrame(50);
    window.viewer()->setFocus();
    QTest::keyClick(&window, Qt::Key_Right);
    QCOMPARE(window.document()->currentFrame(), 51);
    QTest::keyClick(&window, Qt::Key_Left);
    QTest::keyClick(&window, Qt::Key_Left);
    QCOMPARE(window.document()->currentFrame(), 49);
    QTest::keyClick(&window, Qt::Key_End);
    QCOMPARE(window.document()->currentFrame(), 1196);
    QTest::keyClick(&window, Qt::Key_Home);
    QCOMPARE(window.document()->currentFrame(), 0);
    // A marker is one undoable edit.
    QTest::keyClick(&window, Qt::Key_M);
    QCOMPARE(window.document()->markers().size(), std::size_t{1});
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(window.document()->markers().size(), std::size_t{0});
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(window.document()->markers().size(), std::size_t{1});
  }

  void dropOpensTheFile() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(salsaPath())});
    const QPoint centre = window.rect().center();
    QDragEnterEvent enter(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(centre), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &drop);
    QTRY_COMPARE_WITH_TIMEOUT(window.document()->clipCount(), 1, 20000);
    QCOMPARE(QString::fromStdString(window.document()->activeClip()->clip->name),
             QString("60_10_scaled"));

    QMimeData text;
    text.setText("not a file");
    QDragEnterEvent refused(centre, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &refused);
    QVERIFY(!refused.isAccepted());
  }

  void settingsPersist() {
    {
      MainWindow window;
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QVERIFY(openAndWait(window, {salsaPath()}));
      ViewOptions options = window.viewer()->options();
      options.onionSkins = true;
      options.onionCount = 7;
      options.showTrail = false;
      window.viewer()->setOptions(options);
      window.playback()->setSpeed(0.5);
      window.timeline()->ruler()->setShowCounts(true);
      window.timeline()->ruler()->setTempo(96);
      window.inspector()->hide();
      window.close();
    }
    MainWindow again;
    again.show();
    QVERIFY(QTest::qWaitForWindowExposed(&again));
    QVERIFY(again.viewer()->options().onionSkins);
    QCOMPARE(again.viewer()->options().onionCount, 7);
    QVERIFY(!again.viewer()->options().showTrail);
    QCOMPARE(again.playback()->speed(), 0.5);
    QVERIFY(again.timeline()->ruler()->showsCounts());
    QCOMPARE(again.timeline()->ruler()->tempo(), 96.0);
    QVERIFY(!again.inspector()->isVisible());
    QVERIFY(!again.recentFiles().isEmpty());
    QCOMPARE(again.recentFiles().front(), QFileInfo(salsaPath()).absoluteFilePath());
    // The inspector's spin box shows the restored value too.
    QCOMPARE(again.inspector()->onionCountBox()->value(), 7);
  }

  void badFileShowsAnErrorAndTheEditorKeepsWorking() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("broken.bvh");
    {
      QFile file(bad);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 zero\n}\n");
    }
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openFiles({bad});
    QMessageBox* box = nullptr;
    QVERIFY(QTest::qWaitFor(
        [&] { return (box = window.findChild<QMessageBox*>("OpenErrorDialog")); }, 20000));
    QVERIFY(box->isVisible());
    QVERIFY2(box->informativeText().contains("broken.bvh"), qPrintable(box->informativeText()));
    QVERIFY2(box->informativeText().contains(":4"),
             qPrintable(box->informativeText()));  // the line
    QCOMPARE(window.document()->clipCount(), 0);
    // The status bar no longer says it is reading the file (issue 18).
    const QString status = window.statusBar()->currentMessage();
    QVERIFY2(!status.startsWith("Reading") && status.contains("broken.bvh"), qPrintable(status));
    box->accept();

    QVERIFY(openAndWait(window, {salsaPath()}));
    QCOMPARE(window.document()->clipCount(), 1);
    window.document()->setCurrentFrame(300);
    QVERIFY(viewerPainted(window));
    QCOMPARE(window.viewer()->lastDrawnScene().characters.size(), std::size_t{1});
  }

  void glbOpensThroughAssimp() {
    // A GLB the editor itself exported (issue 8: other formats through Assimp), opened as a user
    // opens any file: the same frames, and the same pose at a frame.
    QTemporaryDir dir;
    const Clip source = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_10_scaled.bvh"));
    ExportOptions options;
    options.range = FrameSpan{0, 120};
    const QString glb = dir.filePath("take.glb");
    exportClip(source, glb.toStdString(), options);

    MainWindow window(MainWindow::Options{.useSettings = false});
    QVERIFY(openAndWait(window, {glb}));
    QCOMPARE(window.document()->clipCount(), 1);
    const Clip& opened = *window.document()->activeClip()->clip;
    QCOMPARE(opened.motion.frameCount(), 120);
    const WorldPose expected =
        forwardKinematics(source.skeleton, source.motion.posture(source.skeleton, 60));
    const WorldPose actual =
        forwardKinematics(opened.skeleton, opened.motion.posture(opened.skeleton, 60));
    const auto head = opened.skeleton.findJoint("head");
    QVERIFY(head.has_value());
    const auto sourceHead = source.skeleton.findJoint("head");
    const double gap = (expected.jointPositions[*sourceHead] - actual.jointPositions[*head]).norm();
    QVERIFY2(gap < 1e-4 * source.skeleton.restHeight(), qPrintable(QString::number(gap)));
  }

  void missingFileIsReportedToo() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    QString message;
    connect(&window, &MainWindow::filesFailed, this, [&](const QString& m) { message = m; });
    window.openFiles({"/nonexistent/none.bvh"});
    QTRY_VERIFY_WITH_TIMEOUT(!message.isEmpty(), 10000);
    QVERIFY(message.contains("none.bvh"));
  }
};

CHAOREO_GUI_TEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
