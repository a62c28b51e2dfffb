// The variation workflow in the real main window, as a new user meets it: open the demo,
// train, generate a variation, see its transitions, smooth two of them, undo one, save, quit,
// reopen and find everything as it was. Also every workflow command through the window
// (push, undo, redo), training cancelled, and project files that are corrupt, newer or whose
// clips moved.

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <filesystem>

#include "core/grammar/vocabulary_file.h"
#include "core/io/text_file.h"
#include "core/project/autosave.h"
#include "core/project/project_file.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/document/project_session.h"
#include "ui/graph/transition_graph_dock.h"
#include "ui/graph/transition_graph_view.h"
#include "ui/main_window.h"
#include "ui/vocabulary/vocabulary_dock.h"
#include "ui/workflow/attractor_dock.h"
#include "ui/workflow/attractor_view.h"
#include "ui/workflow/background_task.h"
#include "ui/workflow/grammar_dock.h"
#include "ui/workflow/variation_inspector_dock.h"
#include "ui/workflow/variation_track.h"
#include "ui/workflow/variation_track_dock.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness
namespace fs = std::filesystem;

namespace {

// Two short CMU salsa takes (one skeleton): quick to train, real dance.
QStringList salsaClips() {
  return {testing::salsaTake("60_01_scaled.bvh"), testing::salsaTake("61_01_scaled.bvh")};
}

// Answers every project question without a dialog; errors are recorded.
struct ScriptedPrompts {
  QStringList errors;
  QString clipAnswer;
  bool recover = false;
  int recoveryOffers = 0;

  void install(ProjectSession* project) {
    project->prompts().showError = [this](const QString& title, const QString& m) {
      errors << title + ": " + m;
    };
    project->prompts().locateClip = [this](const MissingClip&) { return clipAnswer; };
    project->prompts().offerRecovery = [this](const RecoveryCandidate&) {
      ++recoveryOffers;
      return recover;
    };
  }
};

bool train(MainWindow& window) {
  if (!window.workflow()->startTraining()) return false;
  window.workflow()->waitForTask();
  return window.document()->model() != nullptr;
}

}  // namespace

class EditorWorkflowTest : public QObject {
  Q_OBJECT

 private:
  testing::ScratchStateHome dir_;  // autosaves go there, never to the user's folder

  QString file(const QString& name) const { return dir_.filePath(name); }

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void newUserWalkthrough() {
    QElapsedTimer clock;
    clock.start();
    const QString projectPath = file("walkthrough.chaoreo");
    std::vector<int> order;
    std::vector<int> fillBegins;
    int transitions = 0;
    {
      MainWindow window(MainWindow::Options{.useSettings = false});
      window.resize(1400, 900);
      window.show();
      ScriptedPrompts prompts;
      prompts.install(window.project());
      QVERIFY(openAndWait(window, salsaClips()));
      QCOMPARE(window.document()->clipCount(), 2);
      QVERIFY(window.windowTitle().startsWith("Untitled"));
      window.document()->setActiveClip(0);  // the user double-clicks the lead's take

      // Train: the statistics table fills, one row per modelled joint.
      QVERIFY(window.workflow()->actions().trainGrammar->isEnabled());
      QVERIFY(train(window));
      const GrammarModel* model = window.document()->model();
      QCOMPARE(window.grammarDock()->table()->rowCount(),
               static_cast<int>(model->modelledJoints().size()));
      QVERIFY(window.grammarDock()->summary()->text().contains("2 clips"));

      // Generate: the variation is shown, the original beside it; the track marks transitions.
      VariationParameters parameters = window.document()->variationParameters();
      parameters.perturbation = Eigen::Vector3d(0.05, 0, 0);
      window.document()->setVariationParameters(parameters);
      window.workflow()->actions().generateVariation->trigger();
      window.workflow()->waitForTask();  // generating runs off the GUI thread
      Document* session = window.document();
      QCOMPARE(session->variationCount(), 1);
      const int shown = window.document()->shownVariationClip();
      QCOMPARE(window.document()->activeClipIndex(), shown);
      QCOMPARE(window.document()->compareClipIndex(), 0);
      QVERIFY(window.document()->isDerived(shown));
      const ProjectVariation& v = session->variation(0).variation;
      transitions = static_cast<int>(v.transitions.size());
      QVERIFY2(transitions >= 3, qPrintable(QString::number(transitions)));
      order = v.order;

      // Scrubbing moves the attractor marker: the highlighted cell is the played posture.
      window.document()->setCurrentFrame(v.transitions[1].index);
      QCOMPARE(window.attractorDock()->view()->currentCell(), v.transitions[1].to);
      // Clicking a cell jumps to the frame that plays its posture (or the nearest one played).
      AttractorView* attractor = window.attractorDock()->view();
      const QPoint middle(attractor->width() / 2, attractor->height() / 2 + 20);
      const int cell = attractor->cellAt(middle);
      QVERIFY(cell >= 0);
      QTest::mouseClick(attractor, Qt::LeftButton, {}, middle);
      const int played = v.order[static_cast<std::size_t>(window.document()->currentFrame())];
      for (int source : v.order) QVERIFY(std::abs(source - cell) >= std::abs(played - cell));

      // Select two transitions by click and shift-click on the track, then smooth them.
      VariationTrack* track = window.variationTrackDock()->track();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      std::vector<int> candidates;
      for (const ProjectTransition& t : v.transitions) {
        if (t.index > 10 && t.index + 10 < static_cast<int>(v.order.size()))
          candidates.push_back(t.index);
      }
      QVERIFY(candidates.size() >= 2);
      const int first = candidates[0];
      const int second = candidates[candidates.size() / 2];
      const int y = track->height() / 2;
      QTest::mouseClick(track, Qt::LeftButton, {}, QPoint(qRound(track->xOfFrame(first)), y));
      QTest::mouseClick(track, Qt::LeftButton, Qt::ShiftModifier,
                        QPoint(qRound(track->xOfFrame(second)), y));
      const std::vector<int> expected = {first, second};
      QCOMPARE(session->selectedTransitions(), expected);
      QVERIFY(window.workflow()->actions().smooth->isEnabled());
      window.workflow()->actions().smooth->trigger();
      window.workflow()->waitForTask();
      QVERIFY2(session->previews().size() == 2,
               qPrintable(window.document()->smoothingFailures().join("; ")));
      // Made as chaoreo-cli smooth makes them: observed walks of the open training clips.
      for (const ProjectFill& fill : session->previews()) QCOMPARE(fill.method, "exemplar");
      // The preview plays in the viewer's variation clip, not yet in the variation.
      QCOMPARE(session->variation(0).variation.fills.size(), std::size_t{0});
      const int undoBefore = window.document()->undoStack()->count();
      window.workflow()->actions().acceptFills->trigger();
      QCOMPARE(session->variation(0).variation.fills.size(), std::size_t{2});
      // Accept is one edit, however many fills it takes.
      QCOMPARE(window.document()->undoStack()->count(), undoBefore + 1);
      QVERIFY(session->previews().empty());

      // Play the result a little, then undo the smoothing and redo it.
      window.document()->setCurrentFrame(first - 8);
      window.playback()->play();
      QTest::qWait(150);
      window.playback()->pause();
      window.document()->undoStack()->undo();
      QCOMPARE(session->variation(0).variation.fills.size(), std::size_t{0});
      window.document()->undoStack()->redo();
      QCOMPARE(session->variation(0).variation.fills.size(), std::size_t{2});
      for (const ProjectFill& f : session->variation(0).variation.fills)
        fillBegins.push_back(f.begin);
      session->setSelectedTransitions({second});
      QVERIFY(window.windowTitle().contains("[*]") || window.isWindowModified());
      QVERIFY(window.isWindowModified());

      // Save, then quit.
      QVERIFY(window.project()->save(projectPath));
      QVERIFY(!window.isWindowModified());
      QVERIFY(window.windowTitle().startsWith("walkthrough"));
      QVERIFY(fs::exists(fs::path(projectPath.toStdString()).replace_extension(".model")));
      QVERIFY(prompts.errors.isEmpty());
      window.close();
    }
    // Reopen: everything as it was.
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    ScriptedPrompts prompts;
    prompts.install(window.project());
    QVERIFY(window.project()->open(projectPath));
    QVERIFY2(prompts.errors.isEmpty(), qPrintable(prompts.errors.join("\n")));
    QCOMPARE(prompts.recoveryOffers, 0);
    Document* session = window.document();
    QVERIFY(session->model() != nullptr);
    QCOMPARE(window.grammarDock()->table()->rowCount(),
             static_cast<int>(session->model()->modelledJoints().size()));
    QCOMPARE(window.document()->clipCount(), 3);  // two takes and the shown variation
    QCOMPARE(session->variationCount(), 1);
    QCOMPARE(session->variation(0).variation.order, order);
    QCOMPARE(static_cast<int>(session->variation(0).variation.transitions.size()), transitions);
    QCOMPARE(session->variation(0).variation.fills.size(), std::size_t{2});
    QCOMPARE(session->variation(0).variation.fills[0].begin, fillBegins[0]);
    QCOMPARE(session->variation(0).variation.fills[1].begin, fillBegins[1]);
    QCOMPARE(session->selectedTransitions().size(), std::size_t{1});
    QCOMPARE(window.document()->activeClipIndex(), window.document()->shownVariationClip());
    QVERIFY(!window.isWindowModified());
    qInfo("walkthrough took %lld ms", static_cast<long long>(clock.elapsed()));
  }

  void modelCommandsUndoRedo() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(openAndWait(window, {salsaClips().front()}));
    Document* session = window.document();
    QUndoStack* stack = window.document()->undoStack();
    QVERIFY(train(window));
    const GrammarModel* trained = session->model();
    QCOMPARE(stack->count(), 1);
    stack->undo();
    QVERIFY(session->model() == nullptr);
    QCOMPARE(window.grammarDock()->table()->rowCount(), 0);
    stack->redo();
    QCOMPARE(session->model(), trained);
    // Save the model and load it back: a second model command.
    const QString modelPath = file("one.model");
    window.workflow()->saveModelTo(modelPath);
    window.workflow()->loadModelFrom(modelPath);
    QCOMPARE(stack->count(), 2);
    QVERIFY(session->model() != trained);
    QCOMPARE(session->model()->edgeCount(), trained->edgeCount());
    stack->undo();
    QCOMPARE(session->model(), trained);
    // A corrupt model file is an error naming the file; the model stays.
    writeFileAtomically(file("bad.model").toStdString(), "CHAOREO-GRAMMAR 1\nnonsense\n");
    QVERIFY_THROWS_EXCEPTION(std::exception, window.workflow()->loadModelFrom(file("bad.model")));
    QCOMPARE(session->model(), trained);

    // Generate: push, undo (the original is shown again), redo.
    QVERIFY(window.workflow()->generateVariation());
    window.workflow()->waitForTask();
    QCOMPARE(session->variationCount(), 1);
    QCOMPARE(window.document()->activeClipIndex(), window.document()->shownVariationClip());
    stack->undo();
    QCOMPARE(session->variationCount(), 0);
    QCOMPARE(window.document()->activeClipIndex(), 0);
    stack->redo();
    QCOMPARE(session->variationCount(), 1);
    QCOMPARE(window.document()->activeClipIndex(), window.document()->shownVariationClip());
    // Smoothing every jarring transition at once: those inside an earlier fill's window are
    // smoothed by that fill, not listed as failures (they were "overlaps the fill before it").
    session->selectJarring();
    const std::size_t selected = session->selectedTransitions().size();
    QVERIFY(window.workflow()->startSmoothing());
    window.workflow()->waitForTask();
    for (const QString& failure : session->smoothingFailures())
      QVERIFY2(!failure.contains("inside the fill"), qPrintable(failure));
    QVERIFY(!session->previews().empty());
    QVERIFY(session->previews().size() < selected);  // the rest lie inside the fills
    window.workflow()->actions().rejectFills->trigger();
    // Reject throws previews away without an edit.
    session->selectJarring();
    std::vector<int> one = {
        session->selectedTransitions().at(session->selectedTransitions().size() / 2)};
    session->setSelectedTransitions(one);
    QVERIFY(window.workflow()->startSmoothing());
    window.workflow()->waitForTask();
    const int count = stack->count();
    if (!session->previews().empty()) {
      window.workflow()->actions().rejectFills->trigger();
      QVERIFY(session->previews().empty());
    }
    QCOMPARE(stack->count(), count);
    QCOMPARE(session->variation(0).variation.fills.size(), std::size_t{0});
  }

  void variationPanelEditsUndoRedo() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    Document* document = window.document();
    QUndoStack* stack = document->undoStack();
    VariationInspectorDock* panel = window.variationInspector();
    const VariationParameters start = document->variationParameters();
    const int steps = stack->count();

    // Spinning one box through several values is one step, and only that field changes.
    QDoubleSpinBox* x = panel->perturbationBox(0);
    x->setValue(0.2);
    x->setValue(0.25);
    x->setValue(0.3);
    QCOMPARE(stack->count(), steps + 1);
    QCOMPARE(document->variationParameters().perturbation.x(), 0.3);
    VariationParameters expected = start;
    expected.perturbation.x() = 0.3;
    QVERIFY(document->variationParameters() == expected);
    // Another field is another step.
    panel->perturbationBox(1)->setValue(0.1);
    QCOMPARE(stack->count(), steps + 2);

    stack->undo();
    QCOMPARE(document->variationParameters().perturbation.y(), start.perturbation.y());
    QCOMPARE(panel->perturbationBox(1)->value(), start.perturbation.y());  // the box follows
    QCOMPARE(document->variationParameters().perturbation.x(), 0.3);
    stack->undo();
    QVERIFY(document->variationParameters() == start);
    QCOMPARE(x->value(), start.perturbation.x());
    QCOMPARE(stack->count(), steps + 2);  // undone, not dropped
    stack->redo();
    QCOMPARE(document->variationParameters().perturbation.x(), 0.3);
    QCOMPARE(x->value(), 0.3);

    // Spinning back to where it started leaves no step behind.
    stack->redo();
    QDoubleSpinBox* z = panel->perturbationBox(2);
    const int before = stack->count();
    const double z0 = z->value();
    z->setValue(z0 + 0.01);
    z->setValue(z0);
    QCOMPARE(stack->count(), before);

    // Picking Lorenz brings its classic a, b, c: one step, undone as one.
    auto* system = panel->findChild<QComboBox*>();  // the first combo box is the system
    QVERIFY(system);
    const VariationParameters rossler = document->variationParameters();
    system->setCurrentIndex(system->findData("lorenz"));
    emit system->activated(system->currentIndex());  // what a user's pick emits
    QCOMPARE(stack->count(), before + 1);
    QCOMPARE(document->variationParameters().system, std::string("lorenz"));
    QCOMPARE(document->variationParameters().systemParameters[1], 28.0);
    stack->undo();
    QVERIFY(document->variationParameters() == rossler);
    QCOMPARE(system->currentData().toString(), QString("rossler"));
  }

  void graphAndVocabularyEditor() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(openAndWait(window, {salsaClips().front()}));
    QVERIFY(train(window));
    Document* session = window.document();
    QUndoStack* stack = window.document()->undoStack();

    // The graph of the joint with most transitions; the lit state follows the playhead.
    TransitionGraphView* graph = window.graphDock()->view();
    QVERIFY(graph->joint() >= 0);
    QVERIFY(!graph->shownStates().empty());
    QVERIFY(graph->shownEdgeCount() > 0);
    const int joint = graph->joint();
    const Clip& clip = *window.document()->activeClip()->clip;
    for (int frame : {0, 200, 400}) {
      window.document()->setCurrentFrame(frame);
      QCOMPARE(graph->currentState(),
               session->model()->snap(joint, clip.motion.rotation(joint, frame)));
    }
    // The user picks how many of the most visited states are drawn.
    QSpinBox* shownBox = window.graphDock()->shownStatesBox();
    const int jointStates = session->model()->stateCount(joint);
    shownBox->setValue(5);
    QCOMPARE(static_cast<int>(graph->shownStates().size()), std::min(5, jointStates));
    shownBox->setValue(shownBox->maximum());
    QCOMPARE(static_cast<int>(graph->shownStates().size()),
             std::min(shownBox->maximum(), jointStates));
    QCOMPARE(graph->joint(), joint);

    // Rename, delete, merge: each a retrained model, each undoable.
    VocabularyDock* vocabulary = window.vocabularyDock();
    const QString name = vocabulary->jointBox()->currentText();
    const int vj = vocabulary->jointBox()->currentData().toInt();
    const int states = session->model()->stateCount(vj);
    QCOMPARE(vocabulary->table()->rowCount(), states);
    QVERIFY(states >= 4);
    const int before = stack->count();
    QVERIFY(vocabulary->renameState(1, "passé"));
    window.workflow()->waitForTask();
    QCOMPARE(QString::fromStdString(session->model()->vocabulary(vj).label(1)), QString("passé"));
    QCOMPARE(vocabulary->jointBox()->currentText(), name);
    QVERIFY(vocabulary->deleteStates({2}));
    window.workflow()->waitForTask();
    QCOMPARE(session->model()->stateCount(vj), states - 1);
    QVERIFY(vocabulary->mergeStates({0, 1}));
    window.workflow()->waitForTask();
    QCOMPARE(session->model()->stateCount(vj), states - 2);
    QCOMPARE(vocabulary->table()->rowCount(), states - 2);
    QCOMPARE(stack->count(), before + 3);
    stack->undo();
    QCOMPARE(session->model()->stateCount(vj), states - 1);
    stack->undo();
    QCOMPARE(session->model()->stateCount(vj), states);
    QCOMPARE(QString::fromStdString(session->model()->vocabulary(vj).label(1)), QString("passé"));
    stack->undo();
    QCOMPARE(QString::fromStdString(session->model()->vocabulary(vj).label(1)), QString());

    // Export, then import into a fresh grammar: the labels come back.
    stack->redo();
    const QString json = file("vocabulary.json");
    vocabulary->exportVocabularies(json);
    QCOMPARE(loadVocabularies(json.toStdString()).at(name.toStdString()).label(1),
             std::string("passé"));
    stack->undo();
    QVERIFY(vocabulary->importVocabularies(json));
    window.workflow()->waitForTask();
    QCOMPARE(QString::fromStdString(session->model()->vocabulary(vj).label(1)), QString("passé"));
  }

  void trainingCancelledLeavesTheModel() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    QVERIFY(openAndWait(window, salsaClips()));
    QVERIFY(window.workflow()->startTraining());
    QVERIFY(window.workflow()->runningTask()->isRunning());
    QVERIFY(!window.workflow()->actions().trainGrammar->isEnabled());  // one job at a time
    window.workflow()->runningTask()->cancel();
    window.workflow()->waitForTask();
    QVERIFY(window.document()->model() == nullptr);
    QCOMPARE(window.document()->undoStack()->count(), 0);
    QVERIFY(window.workflow()->actions().trainGrammar->isEnabled());
  }

  void badProjectFilesChangeNothing() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    ScriptedPrompts prompts;
    prompts.install(window.project());
    QVERIFY(openAndWait(window, {salsaClips().front()}));
    QVERIFY(window.workflow()->generateVariation());
    window.workflow()->waitForTask();
    const QString good = file("good.chaoreo");
    QVERIFY(window.project()->save(good));
    const std::string text = readWholeFile(good.toStdString());

    // Truncated (a crash of some other program), then from a newer Chaoreo.
    writeFileAtomically(file("truncated.chaoreo").toStdString(), text.substr(0, text.size() / 2));
    std::string newer = text;
    newer.replace(newer.find("\"version\": 1"), 12, "\"version\": 99");
    writeFileAtomically(file("newer.chaoreo").toStdString(), newer);
    for (const QString& bad :
         {file("truncated.chaoreo"), file("newer.chaoreo"), file("none.chaoreo")}) {
      prompts.errors.clear();
      QVERIFY(!window.project()->open(bad));
      QCOMPARE(prompts.errors.size(), 1);
      QVERIFY2(prompts.errors[0].contains(QFileInfo(bad).fileName()),
               qPrintable(prompts.errors[0]));
      QCOMPARE(window.document()->fileName(), good);
      QCOMPARE(window.document()->variationCount(), 1);
      QCOMPARE(window.document()->clipCount(), 2);
    }
    QVERIFY(prompts.errors.last().contains("99") || prompts.errors.last().contains("none"));
  }

  void movedClipIsAskedFor() {
    const QString folder = file("moved");
    QDir().mkpath(folder + "/before");
    QDir().mkpath(folder + "/after");
    const QString before = folder + "/before/take.bvh";
    QVERIFY(QFile::copy(salsaClips().front(), before));
    const QString project = folder + "/moved.chaoreo";
    {
      MainWindow window(MainWindow::Options{.useSettings = false});
      QVERIFY(openAndWait(window, {before}));
      QVERIFY(window.workflow()->generateVariation());
      window.workflow()->waitForTask();
      QVERIFY(window.project()->save(project));
    }
    QVERIFY(QFile::rename(before, folder + "/after/take.bvh"));
    MainWindow window(MainWindow::Options{.useSettings = false});
    ScriptedPrompts prompts;
    prompts.install(window.project());
    // Refusing to say where it is opens nothing.
    QVERIFY(!window.project()->open(project));
    QCOMPARE(window.document()->clipCount(), 0);
    prompts.clipAnswer = folder + "/after/take.bvh";
    QVERIFY(window.project()->open(project));
    QCOMPARE(window.document()->variationCount(), 1);
    QCOMPARE(QString::fromStdString(window.document()->clip(0).clip->sourcePath),
             prompts.clipAnswer);
    QVERIFY(window.isWindowModified());  // the new place is not saved yet
  }

  void autosaveIsOfferedAfterACrash() {
    const QString project = file("crash.chaoreo");
    {
      MainWindow window(MainWindow::Options{.useSettings = false});
      ScriptedPrompts prompts;
      prompts.install(window.project());
      QVERIFY(openAndWait(window, {salsaClips().front()}));
      QVERIFY(window.project()->save(project));
      fs::last_write_time(project.toStdString(),
                          fs::last_write_time(project.toStdString()) - std::chrono::seconds(5));
      QVERIFY(window.workflow()->generateVariation());  // an edit after the save...
      window.workflow()->waitForTask();
      QVERIFY(!window.project()->autosaveNow().isEmpty());
      // ...and no clean close: the window goes without closeEvent, as in a crash.
      QVERIFY(QFile::exists(
          QString::fromStdString(autosavePathBeside(project.toStdString()).string())));
    }
    MainWindow window(MainWindow::Options{.useSettings = false});
    ScriptedPrompts prompts;
    prompts.install(window.project());
    prompts.recover = true;
    QVERIFY(window.project()->open(project));
    QCOMPARE(prompts.recoveryOffers, 1);
    QCOMPARE(window.document()->variationCount(), 1);
    QVERIFY(window.isWindowModified());
  }
};

CHAOREO_GUI_TEST_MAIN(EditorWorkflowTest)
#include "editor_workflow_test.moc"
