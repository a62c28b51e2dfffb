#include "app/gui/scripted/window_script.h"

#include <QCoreApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTextStream>
#include <QThread>

#include "ui/app/demo_files.h"
#include "ui/app/demo_tour.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/document/project_session.h"
#include "ui/viewer/viewer_widget.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {
namespace {

// --audio, or the project's own sound track: opened, and its waveform decoded, before the
// script goes on.
bool openSoundForScript(MainWindow& window, const QString& audio) {
  QTextStream err(stderr);
  SoundTrackLoader* loader = window.soundLoader();
  bool failed = false;
  loader->showError = [&err, &failed](const QString& title, const QString& m) {
    err << "chaoreo: " << title << ": " << m << "\n";
    failed = true;
  };
  if (!audio.isEmpty()) {
    loader->open(audio);
    QCoreApplication::processEvents();
  }
  loader->waitUntilIdle();
  QCoreApplication::processEvents();
  return !failed;
}

// The display options of a scripted run, on whatever was opened.
void applyViewOptions(MainWindow& window, const ScriptedRunOptions& options) {
  ViewOptions view = window.viewer()->options();
  view.onionSkins = options.onionCount > 0;
  if (options.onionCount > 0) view.onionCount = options.onionCount;
  if (options.onionStep > 0) view.onionStep = options.onionStep;
  view.showTrail = options.trail;
  view.sideBySide = !options.sameSpace;
  window.viewer()->setOptions(view);
}

// --demo: the tour as the editor runs it, waited for.
bool runDemoForScript(MainWindow& window) {
  QTextStream err(stderr);
  QTextStream out(stdout);
  // Checked first: with nothing to open the editor would ask in a dialog.
  if (const DemoFiles demo = findDemoFiles(); demo.paths().isEmpty()) {
    err << "chaoreo: " << demo.explanation << "\n";
    return false;
  }
  DemoTour* tour = window.openDemo();
  if (!tour) {
    err << "chaoreo: the demo did not start\n";
    return false;
  }
  if (!tour->isDone()) {
    QEventLoop loop;
    QObject::connect(tour, &DemoTour::finished, &loop, &QEventLoop::quit);
    loop.exec();
  }
  QCoreApplication::processEvents();
  if (!tour->isReady()) {
    err << "chaoreo: " << tour->message() << "\n";
    return false;
  }
  const DemoTour::Timings& t = tour->timings();
  out << "demo: " << tour->files().dance << "\n";
  out << "demo: ready in " << t.totalMs << " ms (files " << t.openMs << " ms, training "
      << t.trainMs << " ms, variation " << t.generateMs << " ms)\n";
  return true;
}

}  // namespace

bool openForScript(MainWindow& window, const ScriptedRunOptions& options) {
  QTextStream err(stderr);
  if (!options.project.isEmpty()) {
    window.project()->prompts().showError = [&err](const QString& title, const QString& m) {
      err << "chaoreo: " << title << ": " << m << "\n";
    };
    window.project()->prompts().locateSoundTrack = [](const std::filesystem::path&) {
      return QString();
    };
    return window.project()->open(options.project) && openSoundForScript(window, options.audio);
  }
  QStringList files = options.files;
  if (files.isEmpty() && options.demo) {
    if (!runDemoForScript(window)) return false;
    applyViewOptions(window, options);
    return openSoundForScript(window, options.audio);
  }
  if (files.isEmpty()) {
    const DemoFiles demo = findDemoFiles();
    if (demo.paths().isEmpty()) {
      err << demo.explanation << "\n";
      return false;
    }
    files = demo.paths();
  }
  QStringList errors;
  QObject::connect(&window, &MainWindow::filesFailed, [&errors](const QString& m) { errors << m; });
  window.openFiles(files);
  window.loader()->waitUntilDone();
  QCoreApplication::processEvents();
  for (const QString& e : errors) err << "chaoreo: " << e << "\n";
  Document* document = window.document();
  if (document->clipCount() == 0) return false;
  document->setActiveClip(0);
  if (options.compare && document->clipCount() > 1) document->setCompareClip(1);
  applyViewOptions(window, options);
  return openSoundForScript(window, options.audio) && errors.isEmpty();
}

bool runWorkflowForScript(MainWindow& window, int smoothCount) {
  QTextStream err(stderr);
  WorkflowController* workflow = window.workflow();
  QString problem;
  QObject::connect(workflow, &WorkflowController::statusMessage, &window,
                   [&problem](const QString& m) { problem = m; });
  // After the demo's tour the grammar is trained and the variation made already.
  const bool demoDone = window.demoTour() && window.demoTour()->isReady() &&
                        window.document()->model() && window.document()->activeVariation() >= 0;
  if (!demoDone) {
    if (!workflow->startTraining()) {
      err << "chaoreo: training did not start: " << problem << "\n";
      return false;
    }
    workflow->waitForTask();
    if (!window.document()->model()) {
      err << "chaoreo: training failed: " << problem << "\n";
      return false;
    }
    if (!workflow->generateVariation()) {
      err << "chaoreo: " << problem << "\n";
      return false;
    }
    workflow->waitForTask();
    if (window.document()->activeVariation() < 0) {
      err << "chaoreo: " << problem << "\n";
      return false;
    }
  }
  Document* document = window.document();
  document->selectJarring();
  if (smoothCount <= 0) return true;
  // Spread over the variation (not the first few), so the fills are seen apart on the track.
  const std::vector<int> jarring = document->selectedTransitions();
  std::vector<int> chosen;
  for (int i = 0; i < smoothCount && !jarring.empty(); ++i) {
    chosen.push_back(jarring[jarring.size() * static_cast<std::size_t>(i + 1) /
                             static_cast<std::size_t>(smoothCount + 1)]);
  }
  document->setSelectedTransitions(chosen);
  if (!workflow->startSmoothing()) {
    err << "chaoreo: " << problem << "\n";
    return false;
  }
  workflow->waitForTask();
  workflow->acceptPreviews();
  QTextStream out(stdout);
  out << "workflow: smoothed the transitions at frames";
  for (const ProjectFill& fill : document->variation(document->activeVariation()).variation.fills) {
    out << " " << fill.transitionIndex;
  }
  out << "\n";
  return true;
}

bool sizeViewerForScript(MainWindow& window, const QSize& size) {
  for (QDockWidget* dock : window.findChildren<QDockWidget*>()) dock->hide();
  waitForPaint(window);
  for (int attempt = 0; attempt < 6 && window.viewer()->size() != size; ++attempt) {
    window.resize(window.size() + size - window.viewer()->size());
    waitForPaint(window);
  }
  return window.viewer()->size() == size;
}

bool waitForPaint(MainWindow& window, int timeoutMs) {
  const int before = window.viewer()->paintCount();
  window.viewer()->update();
  QElapsedTimer clock;
  clock.start();
  while (window.viewer()->paintCount() == before && clock.elapsed() < timeoutMs) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
  return window.viewer()->paintCount() > before;
}

}  // namespace chaoreo
