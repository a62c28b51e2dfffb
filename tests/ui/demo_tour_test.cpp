// The demo as a new user meets it (`chaoreo --demo`): the bundled salsa take opens, a grammar
// is trained on it and a variation made with its jarring transitions selected, without a
// click; then one transition is smoothed and accepted from there. Fails when the demo does not
// open the dance, train the grammar or make the variation.

#include "ui/app/demo_tour.h"

#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <algorithm>

#include "core/variation/variation_generation.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/app/demo_files.h"
#include "ui/document/training_clips.h"
#include "ui/main_window.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

// How far the body turns from frame f - 1 to f: the sum of every joint's rotation (radians).
double turnAt(const Motion& motion, int f) {
  double sum = 0;
  for (int j = 0; j < motion.jointCount(); ++j)
    sum += motion.rotation(j, f - 1).angularDistance(motion.rotation(j, f));
  return sum;
}

bool contains(const std::vector<int>& values, int value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

}  // namespace

class DemoTourTest : public QObject {
  Q_OBJECT

 private:
  testing::ScratchStateHome dir_;  // autosaves go there, never to the user's folder

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void theBundledDanceIsFound() {
    const DemoFiles demo = findDemoFiles();
    QVERIFY2(!demo.dance.isEmpty(), qPrintable(demo.explanation));
    QVERIFY(QFileInfo(demo.dance).isFile());
    QCOMPARE(QFileInfo(demo.dance).fileName(), QString("salsa-61_10-follow.bvh"));
    QCOMPARE(demo.paths().front(), demo.dance);
  }

  void demoOpensTrainedAndVariedThenSmoothsOne() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.resize(1400, 900);
    window.show();
    DemoTour* tour = window.openDemo();
    QVERIFY(tour);
    QSignalSpy finished(tour, &DemoTour::finished);
    QVERIFY(finished.wait(60000));
    QVERIFY2(tour->isReady(), qPrintable(tour->message()));
    Document* document = window.document();

    // The dance is open and is the only clip the grammar was trained on; the extras are
    // open beside it, unticked.
    const QString dance = QFileInfo(tour->files().dance).canonicalFilePath();
    const std::vector<int> training = trainingClips(*document);
    QCOMPARE(training.size(), std::size_t{1});
    const LoadedClip& trained = document->clip(training.front());
    QCOMPARE(QFileInfo(QString::fromStdString(trained.clip->sourcePath)).canonicalFilePath(),
             dance);
    QCOMPARE(trained.clip->motion.frameCount(), 1197);
    int capture = 0;
    for (int i = 0; i < document->clipCount(); ++i) capture += document->isDerived(i) ? 0 : 1;
    QCOMPARE(capture, static_cast<int>(tour->files().paths().size()));

    // A grammar, a variation of the dance shown, its jarring transitions selected: Smooth is
    // the next thing to press. The demo's own work leaves nothing to save.
    QVERIFY(document->model());
    QCOMPARE(document->variationCount(), 1);
    const int active = document->activeVariation();
    QCOMPARE(active, 0);
    QCOMPARE(document->variation(active).variation.sourceClip, training.front());
    QCOMPARE(document->activeClipIndex(), document->shownVariationClip());
    std::vector<int> jarring;
    for (const ProjectTransition& t : document->variation(active).variation.transitions) {
      if (t.jarring) jarring.push_back(t.index);
    }
    QVERIFY2(jarring.size() >= 3, qPrintable(QString::number(jarring.size())));
    QCOMPARE(document->selectedTransitions(), jarring);
    QVERIFY(window.workflow()->actions().smooth->isEnabled());
    QVERIFY(!document->isModified());
    QVERIFY(tour->timings().openMs >= 0 && tour->timings().trainMs >= 0 &&
            tour->timings().generateMs >= 0);

    // Smooth one of them (away from the ends, so its fill has room), then accept it.
    const int frames = static_cast<int>(document->variation(active).variation.order.size());
    const auto inside = std::find_if(jarring.begin(), jarring.end(),
                                     [frames](int t) { return t > 30 && t + 30 < frames; });
    QVERIFY(inside != jarring.end());
    const int chosen = *inside;
    const double seamBefore = turnAt(document->playedVariation(active)->motion, chosen);
    document->setSelectedTransitions({chosen});
    QSignalSpy smoothed(window.workflow(), &WorkflowController::smoothingFinished);
    window.workflow()->actions().smooth->trigger();
    QVERIFY(smoothed.wait(60000));
    QCOMPARE(smoothed.front().at(0).toInt(), 1);  // one fill found
    QCOMPARE(document->previews().size(), std::size_t{1});
    QCOMPARE(window.workflow()->acceptPreviews(), 1);

    // The fill is there, over the transition, and is what plays; the transition no longer
    // counts as jarring (Select Jarring leaves it out).
    const ProjectVariation& v = document->variation(active).variation;
    QCOMPARE(v.fills.size(), std::size_t{1});
    const ProjectFill& fill = v.fills.front();
    QCOMPARE(fill.transitionIndex, chosen);
    QVERIFY(fill.begin <= chosen && chosen < fill.end);
    QVERIFY(fill.frameCount() > 0);
    QVERIFY(overlapsFill(v, chosen, chosen + 1));
    const std::shared_ptr<const Clip> played = document->playedVariation(active);
    const int middle = fill.begin + fill.frameCount() / 2;
    const Eigen::Quaterniond& root = played->motion.rotation(0, middle);
    QVERIFY(root.angularDistance(fill.rotations[static_cast<std::size_t>(middle - fill.begin)][0]) <
            1e-6);
    const double seamAfter = turnAt(played->motion, chosen);
    qInfo("the body turns %.3f rad at frame %d before the fill, %.3f after", seamBefore, chosen,
          seamAfter);
    QVERIFY(seamAfter < seamBefore);
    document->selectJarring();
    QVERIFY(!contains(document->selectedTransitions(), chosen));
    QVERIFY(document->selectedTransitions().size() < jarring.size());
    QVERIFY(document->isModified());  // the user's edit, this time
  }
};

CHAOREO_GUI_TEST_MAIN(DemoTourTest)
#include "demo_tour_test.moc"
