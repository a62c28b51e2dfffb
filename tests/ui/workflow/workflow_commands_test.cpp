// Every workflow command pushed, undone and redone; the document saved to a project and read
// back; recovery of an autosave left by an editor killed with SIGKILL.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <filesystem>

#include "core/io/bvh_import.h"
#include "core/project/autosave.h"
#include "core/project/project_file.h"
#include "tests/support/corpus.h"
#include "tests/ui/support/fill_fixture.h"
#include "ui/commands/accept_fill_command.h"
#include "ui/commands/generate_variation_command.h"
#include "ui/document/document.h"
#include "ui/workflow/variation_track.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const Clip> danceClip() {
  return testing::shortDanceClip();
}

LoadedClip danceLoaded() {
  return {danceClip(), ClipExtent{}};
}

GeneratedVariation makeOne(const std::string& name, double perturbation = 0.5) {
  VariationParameters p;
  p.perturbation = Eigen::Vector3d(perturbation, 0, 0);
  return generateVariation(*danceClip(), 0, p, name);
}

// A fill over frames [begin, begin + 3) holding source frame 0's posture three times.
ProjectFill fillAt(int begin) {
  return testing::postureFill(*danceClip(), begin);
}

bool sameRotation(const Clip& a, int frameA, const Clip& b, int frameB, int joint) {
  return a.motion.rotation(joint, frameA).angularDistance(b.motion.rotation(joint, frameB)) < 1e-9;
}

// Every frame of every joint, bit for bit: "" or the first difference.
QString firstDifference(const Clip& a, const Clip& b) {
  if (a.motion.frameCount() != b.motion.frameCount())
    return QString("%1 frames, %2").arg(a.motion.frameCount()).arg(b.motion.frameCount());
  for (int f = 0; f < a.motion.frameCount(); ++f) {
    for (int j = 0; j < a.skeleton.jointCount(); ++j) {
      if (a.motion.rotation(j, f).coeffs() != b.motion.rotation(j, f).coeffs() ||
          a.motion.localTranslation(a.skeleton, j, f) !=
              b.motion.localTranslation(b.skeleton, j, f))
        return QString("frame %1 joint %2").arg(f).arg(j);
    }
  }
  return {};
}

}  // namespace

class WorkflowCommandsTest : public QObject {
  Q_OBJECT

 private slots:
  void generateVariationPushUndoRedo() {
    Document document;
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    QSignalSpy changed(&document, &Document::variationsChanged);
    const GeneratedVariation result = makeOne("v1");
    stack.push(new GenerateVariationCommand(&document, result));
    QCOMPARE(document.variationCount(), 1);
    QCOMPARE(document.activeVariation(), 0);
    QCOMPARE(document.variation(0).variation.order, result.variation.order);
    QCOMPARE(document.playedVariation(0)->motion.frameCount(),
             static_cast<int>(result.variation.order.size()));
    stack.undo();
    QCOMPARE(document.variationCount(), 0);
    QCOMPARE(document.activeVariation(), -1);
    stack.redo();
    QCOMPARE(document.variationCount(), 1);
    QCOMPARE(document.variation(0).variation.transitions.size(),
             result.variation.transitions.size());
    QCOMPARE(changed.count(), 3);
    QVERIFY(stack.text(0).contains("v1"));
  }

  void acceptFillPushUndoRedo() {
    Document document;
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    stack.push(new GenerateVariationCommand(&document, makeOne("v")));
    const auto before = document.playedVariation(0);
    const int joint = 3;
    stack.push(new AcceptFillCommand(&document, 0, fillAt(30)));
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{1});
    const auto after = document.playedVariation(0);
    QVERIFY(sameRotation(*after, 31, *danceClip(), 0, joint));
    QVERIFY(sameRotation(*after, 40, *before, 40, joint));
    stack.undo();
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{0});
    QVERIFY(sameRotation(*document.playedVariation(0), 31, *before, 31, joint));
    stack.redo();
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{1});
    // A second fill before the first is kept sorted; undoing it leaves the first in place.
    stack.push(new AcceptFillCommand(&document, 0, fillAt(10)));
    QCOMPARE(document.variation(0).variation.fills[0].begin, 10);
    stack.undo();
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{1});
    QCOMPARE(document.variation(0).variation.fills[0].begin, 30);
    // Undo everything, back to no variation.
    while (stack.canUndo()) stack.undo();
    QCOMPARE(document.variationCount(), 0);
  }

  // Accepting N fills is one edit: one command, the variation replayed once (not once per
  // fill), and its undo gives back the frames as they were, exactly.
  void acceptManyFillsIsOneEditUndoneExactly() {
    Document document;
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    stack.push(new GenerateVariationCommand(&document, makeOne("v")));
    stack.push(new AcceptFillCommand(&document, 0, fillAt(100)));  // accepted earlier
    const Clip before = *document.playedVariation(0);
    QSignalSpy changed(&document, &Document::variationChanged);
    stack.push(new AcceptFillCommand(&document, 0,
                                     std::vector<ProjectFill>{fillAt(60), fillAt(10), fillAt(30)}));
    QCOMPARE(stack.count(), 3);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(stack.text(2), QString("Smooth 3 transition(s)"));
    std::vector<int> begins;
    for (const ProjectFill& f : document.variation(0).variation.fills) begins.push_back(f.begin);
    QCOMPARE(begins, (std::vector<int>{10, 30, 60, 100}));
    const Clip after = *document.playedVariation(0);
    for (int frame : {11, 31, 61, 101}) QVERIFY(sameRotation(after, frame, *danceClip(), 0, 3));
    stack.undo();
    QCOMPARE(changed.count(), 2);
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{1});
    QCOMPARE(firstDifference(*document.playedVariation(0), before), QString());
    stack.redo();
    QCOMPARE(firstDifference(*document.playedVariation(0), after), QString());
    stack.undo();
    stack.undo();  // and the one before it, on its own
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{0});
    // Fills that overlap (each other or an accepted one) change nothing.
    const Clip bare = *document.playedVariation(0);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             document.insertFills(0, {fillAt(10), fillAt(11)}));
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{0});
    QCOMPARE(firstDifference(*document.playedVariation(0), bare), QString());
  }

  // The editor's Accept (every preview) through the controller: one undo step for all, and its
  // undo restores the shown variation's frames exactly.
  void acceptPreviewsUndoRestoresExactFrames() {
    QWidget window;
    Document document;
    WorkflowController workflow(&document, &window);
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    stack.push(new GenerateVariationCommand(&document, makeOne("v")));
    const int steps = stack.count();
    const Clip before = *document.playedVariation(0);
    const int shown = document.shownVariationClip();
    QVERIFY(shown >= 0);
    const Clip shownBefore = *document.clip(shown).clip;
    // Five previews; the sixth overlaps the first and is left out, as before.
    document.setPreviews(
        {fillAt(20), fillAt(50), fillAt(80), fillAt(110), fillAt(140), fillAt(21)});
    QSignalSpy clipChanged(&document, &Document::clipChanged);
    QSignalSpy status(&workflow, &WorkflowController::statusMessage);
    QCOMPARE(workflow.acceptPreviews(), 5);
    // The one left out is said, not dropped in silence (issue 18 item 10: "43 of 44").
    QVERIFY(!status.isEmpty());
    const QString said = status.last().at(0).toString();
    QVERIFY2(said.contains("Accepted 5") && said.contains("1 left out"), qPrintable(said));
    // The shown clip is rebuilt once, with the fills: not first without the previews as well
    // (a copy of the whole clip and its extent, 30-45 ms for a salsa take, thrown away).
    int shownRebuilt = 0;
    for (const QList<QVariant>& args : clipChanged) shownRebuilt += args.at(0).toInt() == shown;
    QCOMPARE(shownRebuilt, 1);
    QCOMPARE(stack.count(), steps + 1);
    QVERIFY(document.previews().empty());
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{5});
    for (int frame : {21, 51, 81, 111, 141})
      QVERIFY(sameRotation(*document.clip(shown).clip, frame, *danceClip(), 0, 3));
    stack.undo();
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{0});
    QCOMPARE(firstDifference(*document.playedVariation(0), before), QString());
    QCOMPARE(firstDifference(*document.clip(shown).clip, shownBefore), QString());
    stack.redo();
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{5});
  }

  // Why a transition was not smoothed is on its own tooltip, and the status line says how many
  // (issue 18 item 10: the reasons joined into one line ran past the window's edge).
  void aFailedTransitionSaysWhyOnItsTooltip() {
    Document document;
    document.addClip(danceLoaded());
    document.undoStack()->push(new GenerateVariationCommand(&document, makeOne("v")));
    const auto& transitions = document.variation(0).variation.transitions;
    QVERIFY(transitions.size() >= 2);
    const int failed = transitions[0].index;
    const int other = transitions[1].index;
    document.setSmoothingFailures({{failed, "no path within the search's memory"}});
    VariationTrack track(&document);
    QVERIFY2(track.transitionToolTip(failed).contains(
                 "not smoothed: no path within the search's memory"),
             qPrintable(track.transitionToolTip(failed)));
    QVERIFY(!track.transitionToolTip(other).contains("not smoothed"));
    QCOMPARE(document.smoothingFailures(),
             QStringList{QString("frame %1: no path within the search's memory").arg(failed)});
  }

  void removeFillPushUndoRedo() {
    Document document;
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    stack.push(new GenerateVariationCommand(&document, makeOne("v")));
    stack.push(new AcceptFillCommand(&document, 0, fillAt(10)));
    stack.push(new AcceptFillCommand(&document, 0, fillAt(30)));
    stack.push(new RemoveFillCommand(&document, 0, 0));
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{1});
    QCOMPARE(document.variation(0).variation.fills[0].begin, 30);
    stack.undo();
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{2});
    QCOMPARE(document.variation(0).variation.fills[0].begin, 10);
    stack.redo();
    QCOMPARE(document.variation(0).variation.fills[0].begin, 30);
  }

  void selectJarringSkipsFilledTransitions() {
    Document document;
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    // A low jarring threshold, so that this short clip has several jarring seams.
    VariationParameters p;
    p.perturbation = Eigen::Vector3d(1.5, 0, 0);
    p.jarringThreshold = 0.01;
    stack.push(new GenerateVariationCommand(&document, generateVariation(*danceClip(), 0, p, "v")));
    const auto& transitions = document.variation(0).variation.transitions;
    std::vector<int> jarring;
    for (const auto& t : transitions) {
      if (t.jarring) jarring.push_back(t.index);
    }
    QVERIFY2(jarring.size() >= 2, "the test variation needs two jarring transitions");
    document.selectJarring();
    QCOMPARE(document.selectedTransitions(), jarring);
    ProjectFill f = fillAt(jarring[0] - 1);
    stack.push(new AcceptFillCommand(&document, 0, f));
    document.selectJarring();
    QVERIFY(std::find(document.selectedTransitions().begin(), document.selectedTransitions().end(),
                      jarring[0]) == document.selectedTransitions().end());
  }

  void trackClickAndShiftClickSelect() {
    Document document;
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    stack.push(new GenerateVariationCommand(&document, makeOne("v")));
    VariationTrack track(&document);
    track.resize(1200, 64);
    const auto& transitions = document.variation(0).variation.transitions;
    QVERIFY(transitions.size() >= 2);
    const int a = transitions.front().index;
    const int b = transitions.back().index;
    auto xOf = [&](int frame) {
      return QPoint(static_cast<int>(std::lround(track.xOfFrame(frame))), 30);
    };
    QTest::mouseClick(&track, Qt::LeftButton, Qt::NoModifier, xOf(a));
    QCOMPARE(document.selectedTransitions(), std::vector<int>{a});
    QTest::mouseClick(&track, Qt::LeftButton, Qt::ShiftModifier, xOf(b));
    QCOMPARE(document.selectedTransitions(), (std::vector<int>{a, b}));
    QTest::mouseClick(&track, Qt::LeftButton, Qt::ShiftModifier, xOf(a));
    QCOMPARE(document.selectedTransitions(), std::vector<int>{b});
  }

  void projectSaveLoadRoundTrip() {
    const fs::path folder =
        fs::temp_directory_path() / ("chaoreo-wf-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    Document document;
    document.addClip(danceLoaded());
    QUndoStack& stack = *document.undoStack();
    stack.push(new GenerateVariationCommand(&document, makeOne("first", 0.5)));
    stack.push(new GenerateVariationCommand(&document, makeOne("second", 1.5)));
    stack.push(new AcceptFillCommand(&document, 1, fillAt(20)));
    document.setSelectedTransitions({document.variation(1).variation.transitions.front().index});

    Project project;
    project.clips.push_back({"dance",
                             danceClip()->sourcePath,
                             true,
                             240,
                             danceClip()->skeleton.jointCount(),
                             0.0,
                             {},
                             {}});
    project.variations = document.projectVariations();
    project.view.activeVariation = document.activeVariation();
    project.view.selectedTransitions = document.selectedTransitions();
    saveProject(folder / "p.chaoreo", project);

    const Project loaded = loadProject(folder / "p.chaoreo");
    Document restored;
    restored.addClip(danceLoaded());
    restored.restoreVariations(replayVariations(loaded.variations, {danceLoaded()}),
                               loaded.view.activeVariation, loaded.view.selectedTransitions);
    QCOMPARE(restored.variationCount(), 2);
    QCOMPARE(restored.activeVariation(), 1);
    QCOMPARE(restored.selectedTransitions(), document.selectedTransitions());
    for (int v = 0; v < 2; ++v) {
      QCOMPARE(restored.variation(v).variation.order, document.variation(v).variation.order);
      QCOMPARE(restored.variation(v).trajectory.size(), document.variation(v).trajectory.size());
      QCOMPARE(restored.variation(v).trajectory.back(), document.variation(v).trajectory.back());
      const Clip& a = *restored.playedVariation(v);
      const Clip& b = *document.playedVariation(v);
      QCOMPARE(a.motion.frameCount(), b.motion.frameCount());
      for (int f = 0; f < a.motion.frameCount(); f += 7) QVERIFY(sameRotation(a, f, b, f, 5));
    }
    fs::remove_all(folder);
  }

  void recoveryAfterKill() {
    const fs::path folder =
        fs::temp_directory_path() / ("chaoreo-wfk-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    const fs::path projectPath = folder / "dance.chaoreo";
    Project saved;
    saved.clips.push_back({"dance",
                           danceClip()->sourcePath,
                           true,
                           240,
                           danceClip()->skeleton.jointCount(),
                           0.0,
                           {},
                           {}});
    saveProject(projectPath, saved);
    fs::last_write_time(projectPath, fs::last_write_time(projectPath) - std::chrono::seconds(5));

    // The "editor": generates, smooths, autosaves, then keeps autosaving until SIGKILL.
    const pid_t child = ::fork();
    if (child == 0) {
      Document document;
      document.addClip(danceLoaded());
      QUndoStack& stack = *document.undoStack();
      stack.push(new GenerateVariationCommand(&document, makeOne("unsaved")));
      stack.push(new AcceptFillCommand(&document, 0, fillAt(20)));
      Project p = saved;
      p.variations = document.projectVariations();
      p.view.activeVariation = 0;
      for (;;) writeAutosave(p, projectPath);
    }
    QVERIFY(child > 0);
    // Kill it mid-loop: once its first autosave exists, after a little more autosaving.
    QTRY_VERIFY_WITH_TIMEOUT(fs::exists(autosavePathBeside(projectPath)), 30000);
    QTest::qWait(50 + std::rand() % 100);
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);

    const auto recovery = findRecovery(projectPath);
    QVERIFY(recovery.has_value());
    QCOMPARE(recovery->project.variations.size(), std::size_t{1});
    Document document;
    document.addClip(danceLoaded());
    document.restoreVariations(replayVariations(recovery->project.variations, {danceLoaded()}),
                               recovery->project.view.activeVariation, {});
    QCOMPARE(document.variation(0).variation.name, std::string("unsaved"));
    QCOMPARE(document.variation(0).variation.fills.size(), std::size_t{1});
    QCOMPARE(document.variation(0).variation.order, makeOne("x").variation.order);
    fs::remove_all(folder);
  }
};

}  // namespace chaoreo

QTEST_MAIN(chaoreo::WorkflowCommandsTest)
#include "workflow_commands_test.moc"
