// Issue 18 item 9: the dancer's state labels survive training again (Ctrl+T), and renaming a
// label in the vocabulary editor leaves the Grammar summary's moving-joint count alone.

#include <QComboBox>
#include <QLabel>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTest>
#include <numbers>

#include "core/grammar/vocabulary_file.h"
#include "tests/support/corpus.h"
#include "tests/ui/gui_test_main.h"
#include "tests/ui/support/editor_harness.h"
#include "ui/main_window.h"
#include "ui/vocabulary/vocabulary_dock.h"
#include "ui/workflow/grammar_dock.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
using namespace chaoreo::testing;  // the editor harness

namespace {

QString salsaClip() {
  return testing::salsaTake("60_01_scaled.bvh");
}

// "... 43 modelled joints (17 moving) ..." -> 17.
int movingJoints(MainWindow& window) {
  const QString text = window.grammarDock()->summary()->text();
  const QRegularExpressionMatch m = QRegularExpression(R"(\((\d+) moving\))").match(text);
  return m.hasMatch() ? m.captured(1).toInt() : -1;
}

// Ctrl+T, as the user presses it, then the background training to its end.
void trainAgain(MainWindow& window) {
  QVERIFY(window.workflow()->actions().trainGrammar->isEnabled());
  window.workflow()->actions().trainGrammar->trigger();
  window.workflow()->waitForTask();
}

struct Labelled {
  int joint = -1;
  int state = -1;
  Eigen::Quaterniond orientation;
};

}  // namespace

class RetrainingLabelsTest : public QObject {
  Q_OBJECT

 private slots:
  void labelsSurviveTrainingAgain() {
    MainWindow window(MainWindow::Options{.useSettings = false});
    window.show();
    window.openFiles({salsaClip()});
    QTRY_VERIFY_WITH_TIMEOUT(!window.loader()->isBusy(), 30000);
    Document* document = window.document();
    trainAgain(window);
    QVERIFY(document->model());
    const int moving = movingJoints(window);
    QVERIFY(moving > 0);
    QVERIFY(moving < static_cast<int>(document->model()->modelledJoints().size()));
    VocabularyDock* editor = window.vocabularyDock();
    const int listed = editor->jointBox()->count();  // the moving joints
    QCOMPARE(listed, moving);

    // The dancer names two states of a limb's joint (not the root, which cannot be masked).
    for (int i = 0; i < editor->jointBox()->count(); ++i) {
      const int j = editor->jointBox()->itemData(i).toInt();
      if (document->model()->skeleton().joints[j].parent >= 0 &&
          document->model()->stateCount(j) >= 4) {
        editor->jointBox()->setCurrentIndex(i);
        break;
      }
    }
    const int joint = editor->jointBox()->currentData().toInt();
    QVERIFY(document->model()->skeleton().joints[joint].parent >= 0);
    QVERIFY(document->model()->stateCount(joint) >= 4);
    QVERIFY(editor->renameState(1, "passé"));
    window.workflow()->waitForTask();
    QVERIFY(editor->renameState(3, "arms open"));
    window.workflow()->waitForTask();
    QCOMPARE(QString::fromStdString(document->model()->vocabulary(joint).label(1)), "passé");
    // Renaming is not retraining the joints' motion: the summary and the editor keep counting
    // the same joints as moving.
    QCOMPARE(movingJoints(window), moving);
    QCOMPARE(editor->jointBox()->count(), listed);
    const Vocabulary named = document->model()->vocabulary(joint);

    // Ctrl+T with nothing changed learns the same states: the labels stay where they were.
    trainAgain(window);
    QCOMPARE(movingJoints(window), moving);
    const Vocabulary& same = document->model()->vocabulary(joint);
    QCOMPARE(same.size(), named.size());
    QCOMPARE(QString::fromStdString(same.label(1)), "passé");
    QCOMPARE(QString::fromStdString(same.label(3)), "arms open");
    QVERIFY(window.statusBar()->currentMessage().startsWith("Trained on 1 clip"));
    QVERIFY(!window.statusBar()->currentMessage().contains("not carried"));

    // Ctrl+T after a change of seed learns other states: each label goes to the new state
    // nearest the orientation it named (within the error bound), or the status line says so.
    TrainingOptions options = document->trainingOptions();
    options.vocabulary.seed += 1;
    document->setTrainingOptions(options);
    trainAgain(window);
    const Vocabulary& moved = document->model()->vocabulary(joint);
    const double bound = options.vocabulary.errorBoundDeg;
    int carried = 0;
    for (int s : {1, 3}) {
      const Snap snap = moved.snap(named.state(s));
      const double angle = snap.angle * 180.0 / std::numbers::pi;
      const std::string& label = named.label(s);
      if (angle <= bound) {
        QCOMPARE(moved.label(snap.state), label);
        ++carried;
      } else {
        QVERIFY2(window.statusBar()->currentMessage().contains(QString::fromStdString(label)),
                 qPrintable(window.statusBar()->currentMessage()));
      }
    }
    QVERIFY(carried > 0);  // this seed moves the states a little, not away from both postures

    // Masking the joint out leaves its labels nowhere to go: the status line names them.
    options.maskedJoints = {document->model()->skeleton().joints[joint].name};
    document->setTrainingOptions(options);
    trainAgain(window);
    QVERIFY(!document->model()->isModelled(joint));
    const QString status = window.statusBar()->currentMessage();
    QVERIFY2(status.contains("not carried") && status.contains("passé"), qPrintable(status));
  }
};

CHAOREO_GUI_TEST_MAIN(RetrainingLabelsTest)
#include "retraining_labels_test.moc"
