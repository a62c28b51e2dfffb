// The smoothing controls beside the track's Smooth button, in the real main window: the dancer
// picks a fill length in frames, seconds or counts and keep-length or insert; each edit is one
// undo step, Smooth fills with it, and the project saves and reopens it.

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QTest>
#include <QUndoStack>

#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/document/document.h"
#include "ui/document/project_session.h"
#include "ui/main_window.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;

namespace {

struct Controls {
  QDoubleSpinBox* length = nullptr;
  QComboBox* unit = nullptr;
  QComboBox* mode = nullptr;
};

Controls controlsOf(MainWindow& window) {
  return {window.findChild<QDoubleSpinBox*>("SmoothingLength"),
          window.findChild<QComboBox*>("SmoothingUnit"),
          window.findChild<QComboBox*>("SmoothingMode")};
}

// What a click on a combo box item does: the item becomes current and activated is emitted.
void choose(QComboBox* box, const QString& text) {
  const int index = box->findText(text);
  QVERIFY2(index >= 0, qPrintable(text));
  box->setCurrentIndex(index);
  emit box->activated(index);
}

}  // namespace

class SmoothingControlsTest : public QObject {
  Q_OBJECT

 private:
  testing::ScratchStateHome dir_;

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void chosenLengthAndModeFillAndAreSaved() {
    const QString projectPath = dir_.filePath("controls.chaoreo");
    {
      MainWindow window(MainWindow::Options{.useSettings = false});
      window.resize(1400, 900);
      window.show();
      QVERIFY(openAndWait(window, {testing::salsaTake("60_01_scaled.bvh")}));
      Document* document = window.document();
      QUndoStack* stack = document->undoStack();
      QVERIFY(window.workflow()->startTraining());
      window.workflow()->waitForTask();
      QVERIFY(window.workflow()->generateVariation());
      window.workflow()->waitForTask();
      QCOMPARE(document->variationCount(), 1);

      Controls c = controlsOf(window);
      QVERIFY(c.length && c.unit && c.mode);
      // The default: the natural length, keeping the dance's length; no number to edit.
      QCOMPARE(document->smoothingChoice(), SmoothingChoice{});
      QVERIFY(!c.length->isEnabled());

      // Three edits, three undo steps: the unit, the value (spun twice: one step), the mode.
      const int before = stack->count();
      choose(c.unit, "frames");
      QVERIFY(c.length->isEnabled());
      c.length->setValue(18);
      c.length->setValue(20);
      choose(c.mode, "insert");
      QCOMPARE(stack->count(), before + 3);
      const SmoothingChoice chosen{
          .mode = SmoothingMode::Insert, .unit = SmoothingChoice::Unit::Frames, .value = 20};
      QCOMPARE(document->smoothingChoice(), chosen);

      // Smooth one transition: its fill is 20 frames, inserted at the cut.
      const ProjectVariation& variation = document->variation(0).variation;
      QVERIFY(!variation.transitions.empty());
      const int cut = variation.transitions[variation.transitions.size() / 2].index;
      document->setSelectedTransitions({cut});
      QVERIFY(window.workflow()->startSmoothing());
      window.workflow()->waitForTask();
      QVERIFY2(document->smoothingFailures().isEmpty(),
               qPrintable(document->smoothingFailures().join("; ")));
      QCOMPARE(document->previews().size(), std::size_t{1});
      const ProjectFill& preview = document->previews().front();
      QVERIFY(preview.inserts());
      QCOMPARE(preview.begin, cut);
      QCOMPARE(preview.frameCount(), 20);
      const int frames = document->playedVariation(0)->motion.frameCount();
      window.workflow()->actions().acceptFills->trigger();
      QCOMPARE(document->playedVariation(0)->motion.frameCount(), frames + 20);

      // Undo the accept and the mode: the control shows keep length again, and a Smooth now
      // replaces 20 frames around the cut instead.
      stack->undo();
      stack->undo();
      QCOMPARE(document->smoothingChoice().mode, SmoothingMode::KeepLength);
      QCOMPARE(c.mode->currentText(), QString("keep length"));
      document->setSelectedTransitions({cut});  // Accept cleared the selection
      QVERIFY(window.workflow()->startSmoothing());
      window.workflow()->waitForTask();
      QCOMPARE(document->previews().size(), std::size_t{1});
      QVERIFY(!document->previews().front().inserts());
      QCOMPARE(document->previews().front().frameCount(), 20);
      QCOMPARE(document->previews().front().end - document->previews().front().begin, 20);
      window.workflow()->actions().rejectFills->trigger();

      // Seconds: half a second of a 30 fps variation is 15 frames.
      choose(c.unit, "seconds");
      QCOMPARE(c.length->value(), 0.5);
      QVERIFY(window.workflow()->startSmoothing());
      window.workflow()->waitForTask();
      QCOMPARE(document->previews().size(), std::size_t{1});
      const double fps = 1.0 / document->playedVariation(0)->motion.frameTime();
      QCOMPARE(document->previews().front().frameCount(), static_cast<int>(std::lround(0.5 * fps)));
      window.workflow()->actions().rejectFills->trigger();

      // Counts need a tempo: without music Smooth refuses and says why.
      choose(c.unit, "counts");
      QVERIFY(!window.workflow()->startSmoothing());
      stack->undo();  // back to seconds
      QCOMPARE(document->smoothingChoice().unit, SmoothingChoice::Unit::Seconds);
      QCOMPARE(c.unit->currentText(), QString("seconds"));
      c.length->setValue(0.75);
      QVERIFY(window.project()->save(projectPath));
      window.close();
    }
    // Reopened, the project smooths as it was left.
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(window.project()->open(projectPath));
    const SmoothingChoice saved{
        .mode = SmoothingMode::KeepLength, .unit = SmoothingChoice::Unit::Seconds, .value = 0.75};
    QCOMPARE(window.document()->smoothingChoice(), saved);
    Controls c = controlsOf(window);
    QCOMPARE(c.unit->currentText(), QString("seconds"));
    QCOMPARE(c.length->value(), 0.75);
    QCOMPARE(c.mode->currentText(), QString("keep length"));
  }
};

CHAOREO_GUI_TEST_MAIN(SmoothingControlsTest)
#include "smoothing_controls_test.moc"
