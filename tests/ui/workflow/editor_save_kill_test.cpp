// Killing the editor with SIGKILL while it saves or autosaves never leaves a corrupt or lost
// project. The test runs itself again as the "editor" (a real MainWindow with a clip and a
// variation, saving and autosaving its project in a loop, an edit before each write) and
// kills it at a different moment each round; the project file and the autosave must then
// both load.

#include <signal.h>
#include <sys/wait.h>

#include <QApplication>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <filesystem>

#include "core/project/autosave.h"
#include "core/project/project_file.h"
#include "tests/support/corpus.h"
#include "ui/app/software_rendering.h"
#include "ui/app/surface_format.h"
#include "ui/commands/add_remove_marker_command.h"
#include "ui/document/project_session.h"
#include "ui/main_window.h"
#include "ui/workflow/workflow_controller.h"

using namespace chaoreo;
namespace fs = std::filesystem;

namespace {

constexpr const char* kChildVariable = "CHAOREO_SAVE_KILL_CHILD";

QString clipPath() {
  return QString::fromStdString(
      testing::corpusFile("cmu-salsa-beemsoft/60_01_scaled.bvh").string());
}

// The editor being killed: never returns.
int runEditorChild(const QString& projectPath) {
  MainWindow window(MainWindow::Options{.useSettings = false});
  window.project()->prompts().showError = [](const QString&, const QString& m) {
    qFatal("child could not save: %s", qPrintable(m));
  };
  window.openFiles({clipPath()});
  window.loader()->waitUntilDone();
  QCoreApplication::processEvents();
  window.workflow()->generateVariation();
  window.workflow()->waitForTask();
  for (int round = 0;; ++round) {
    window.document()->undoStack()->push(
        new AddRemoveMarkerCommand(window.document(), {round % 1000, QString("m%1").arg(round)}));
    if (round % 2 == 0) {
      window.project()->save(projectPath);
    } else {
      window.project()->autosaveNow();
    }
  }
}

}  // namespace

class EditorSaveKillTest : public QObject {
  Q_OBJECT

 private slots:
  void killDuringSaveAndAutosave() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString project = dir.filePath("killed.chaoreo");
    const fs::path autosave = autosavePathBeside(project.toStdString());
    int autosavesLeft = 0;
    for (int round = 0; round < 4; ++round) {
      // Each round waits for its own child's first save.
      fs::remove(project.toStdString());
      fs::remove(autosave);
      QProcess child;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert(kChildVariable, project);
      env.insert("XDG_STATE_HOME", dir.filePath("state"));
      child.setProcessEnvironment(env);
      child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
      child.start(QCoreApplication::applicationFilePath(), {});
      QVERIFY(child.waitForStarted(10000));
      // Once it has saved, let it write a while longer: a different moment each round.
      QTRY_VERIFY_WITH_TIMEOUT(fs::exists(project.toStdString()), 60000);
      QTest::qWait(30 + 47 * round);
      ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
      QVERIFY(child.waitForFinished(10000));
      QCOMPARE(child.exitStatus(), QProcess::CrashExit);

      const Project saved = loadProject(project.toStdString());  // throws if corrupt
      QCOMPARE(saved.clips.size(), std::size_t{1});
      QCOMPARE(saved.variations.size(), std::size_t{1});
      // A save deletes the autosave it supersedes; one left behind must load too.
      if (fs::exists(autosave)) {
        const RecoveryCandidate recovered = readAutosave(autosave);
        QCOMPARE(recovered.project.variations.size(), std::size_t{1});
        QCOMPARE(QString::fromStdString(recovered.projectPath.string()), project);
        ++autosavesLeft;
      }
      // The temporary file a killed save leaves is cleaned up, never mistaken for the project.
      removeStaleSaveTemporaries(project.toStdString());
    }
    qInfo("%d of 4 kills left an autosave behind (it loaded)", autosavesLeft);
  }
};

int main(int argc, char* argv[]) {
  keepFreedMemoryForRendering();
  useEditorSurfaceFormat();
  QApplication application(argc, argv);
  if (const QByteArray path = qgetenv(kChildVariable); !path.isEmpty()) {
    return runEditorChild(QString::fromLocal8Bit(path));
  }
  EditorSaveKillTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "editor_save_kill_test.moc"
