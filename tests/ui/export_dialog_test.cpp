// File -> Export (issue 8): the dialog turns the user's choices into ExportOptions, disables
// what a format cannot use, and the export runs off the GUI thread and writes a file that
// reads back with the clip's motion.

#include "ui/export/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QPointer>
#include <QPushButton>
#include <QRadioButton>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "core/io/assimp_import.h"
#include "core/io/bvh_import.h"
#include "core/motion/forward_kinematics.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "ui/export/export_task.h"
#include "ui/workflow/background_task.h"

using namespace chaoreo;

class ExportDialogTest : public QObject {
  Q_OBJECT

 private:
  static ExportDialog::ClipFacts facts(const QString& folder) {
    return {"take", 200, 120.0, PlayRange{20, 79}, folder};
  }

 private slots:
  void optionsFollowTheFormatAndTheChoices() {
    QTemporaryDir dir;
    ExportDialog dialog(facts(dir.path()));
    auto* order = dialog.findChild<QComboBox*>("exportRotationOrder");
    auto* mesh = dialog.findChild<QCheckBox*>("exportMesh");
    QVERIFY(order && mesh);

    dialog.setPath(dir.filePath("a.bvh"));
    QVERIFY(order->isEnabled());
    QVERIFY(!mesh->isEnabled());
    order->setCurrentText("ZXY");
    mesh->setChecked(true);  // stays off for BVH even if ticked before
    ExportOptions options = dialog.options();
    QCOMPARE(options.rotationOrder.value_or(""), std::string("ZXY"));
    QVERIFY(!options.mesh);
    // The timeline has an in/out range, so it is the default; [in, out] becomes [in, out + 1).
    QVERIFY(options.range.has_value());
    QCOMPARE(options.range->begin, 20);
    QCOMPARE(options.range->end, 80);

    dialog.setPath(dir.filePath("a.glb"));
    QVERIFY(!order->isEnabled());
    QVERIFY(mesh->isEnabled());
    dialog.findChild<QCheckBox*>("exportResample")->setChecked(true);
    dialog.findChild<QDoubleSpinBox*>("exportFps")->setValue(30.0);
    dialog.findChild<QDoubleSpinBox*>("exportScale")->setValue(0.01);
    options = dialog.options();
    QVERIFY(!options.rotationOrder.has_value());
    QVERIFY(options.mesh);
    QCOMPARE(options.framesPerSecond.value_or(0.0), 30.0);
    QCOMPARE(options.scale, 0.01);
    QVERIFY(dialog.problem().isEmpty());
  }

  void badPathsAreExplainedAndBlockExport() {
    QTemporaryDir dir;
    ExportDialog dialog(facts(dir.path()));
    dialog.setPath(dir.filePath("a.fbx"));
    QVERIFY(dialog.problem().contains(".glb"));
    dialog.setPath(dir.filePath("no-such-folder/a.bvh"));
    QVERIFY(dialog.problem().contains("does not exist"));
    dialog.setPath(dir.filePath("a.bvh"));
    QVERIFY(dialog.problem().isEmpty());
  }

  void exportRunsOffTheGuiThreadAndReadsBack() {
    QTemporaryDir dir;
    const auto clip = std::make_shared<const Clip>(
        loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh")));
    ExportOptions options;
    options.range = FrameSpan{100, 160};
    for (const QString& name : {QString("out.bvh"), QString("out.glb")}) {
      ExportOutcome outcome;
      bool done = false;
      QPointer<BackgroundTask> task =
          startExport(nullptr, clip, dir.filePath(name), options, [&](const ExportOutcome& o) {
            outcome = o;
            done = true;
          });
      QTRY_VERIFY_WITH_TIMEOUT(done, 20000);
      QVERIFY2(outcome.error.isEmpty(), qPrintable(outcome.error));
      QVERIFY(!outcome.cancelled);
      QVERIFY(outcome.summary.contains("60 frames"));

      const std::string path = dir.filePath(name).toStdString();
      const Clip back = name.endsWith(".bvh") ? loadBvh(path) : loadWithAssimp(path);
      QCOMPARE(back.motion.frameCount(), 60);
      // Frame 10 of the export is frame 110 of the source: same world position of the root.
      // Frame 10 of the export is frame 110 of the source: every joint (matched by name, as
      // Assimp may add or reorder nodes) is where it was.
      const WorldPose source =
          forwardKinematics(clip->skeleton, clip->motion.posture(clip->skeleton, 110));
      const WorldPose exported =
          forwardKinematics(back.skeleton, back.motion.posture(back.skeleton, 10));
      for (int j = 0; j < clip->skeleton.jointCount(); ++j) {
        const auto match = back.skeleton.findJoint(clip->skeleton.joints[j].name);
        QVERIFY(match.has_value());
        const double gap = (source.jointPositions[j] - exported.jointPositions[*match]).norm();
        QVERIFY2(gap < 1e-4 * clip->skeleton.restHeight(),
                 qPrintable(QString("%1: %2").arg(name).arg(gap)));
      }
    }
  }

  void cancelledExportWritesNothing() {
    QTemporaryDir dir;
    // Long enough (8,000 frames, a few hundred ms to format) that the cancel below always
    // lands before the export ends, however the threads are scheduled.
    const Clip source = loadBvh(testing::corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh"));
    Clip longClip = source;
    longClip.motion = Motion(source.skeleton, 8000, source.motion.frameTime());
    for (int f = 0; f < 8000; ++f) {
      longClip.motion.setPosture(
          f, source.motion.posture(source.skeleton, f % source.motion.frameCount()));
    }
    const auto clip = std::make_shared<const Clip>(std::move(longClip));
    ExportOutcome outcome;
    bool done = false;
    QPointer<BackgroundTask> task =
        startExport(nullptr, clip, dir.filePath("out.bvh"), {}, [&](const ExportOutcome& o) {
          outcome = o;
          done = true;
        });
    task->cancel();
    QTRY_VERIFY_WITH_TIMEOUT(done, 20000);
    QVERIFY(outcome.cancelled);
    QVERIFY(!QFileInfo::exists(dir.filePath("out.bvh")));
  }
};

CHAOREO_GUI_TEST_MAIN(ExportDialogTest)
#include "export_dialog_test.moc"
