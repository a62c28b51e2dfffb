// How files reach the window: the Open dialogs, Open Recent, drops and the command line (a
// project, a sound track or motion clips, read off the GUI thread in one batch with progress
// and Cancel), the save-first question, and the demo.
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QStatusBar>
#include <QUrl>
#include <algorithm>

#include "core/io/clip_loader.h"
#include "ui/app/demo_files.h"
#include "ui/app/demo_tour.h"
#include "ui/app/recent_files.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/document/cut_clip_question.h"
#include "ui/document/project_session.h"
#include "ui/main_window.h"
#include "ui/workflow/background_task.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

void MainWindow::openProjectDialog() {
  if (!saveChangesFirst(tr("Open Project"))) return;
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open Project"), {}, tr("Chaoreo project (*.chaoreo);;All files (*)"));
  if (!path.isEmpty()) openProject(path);
}

bool MainWindow::saveChangesFirst(const QString& title) {
  if (!document_.isModified()) return true;
  const auto answer = QMessageBox::question(
      this, title, tr("Save the changes to %1?").arg(document_.displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  return answer == QMessageBox::Discard ||
         (answer == QMessageBox::Save && saveProjectDialog(false));
}

void MainWindow::openProject(const QString& path) {
  if (project_->open(path)) recentFiles_->add(document_.fileName());
}

bool MainWindow::isProjectFile(const QString& path) {
  return path.endsWith(".chaoreo", Qt::CaseInsensitive);
}

bool MainWindow::saveProjectDialog(bool askForPath) {
  QString path = document_.fileName();
  if (askForPath || path.isEmpty()) {
    path =
        QFileDialog::getSaveFileName(this, tr("Save Project"), document_.displayName() + ".chaoreo",
                                     tr("Chaoreo project (*.chaoreo)"));
    if (path.isEmpty()) return false;
    if (!path.endsWith(".chaoreo")) path += ".chaoreo";
  }
  if (!project_->save(path)) return false;
  recentFiles_->add(document_.fileName());
  return true;
}

void MainWindow::openFiles(const QStringList& paths) {
  // A project among the files (a double-click in the file manager, a drop, Open Recent) opens
  // as the project, replacing the document; the motion files named with it join it.
  const auto project = std::find_if(paths.begin(), paths.end(), isProjectFile);
  if (project != paths.end()) {
    if (!saveChangesFirst(tr("Open Project"))) return;
    openProject(*project);
    QStringList motion;
    for (const QString& path : paths) {
      if (!isProjectFile(path)) motion << path;
    }
    return openFiles(motion);
  }
  // A sound file among them becomes the project's sound track.
  QStringList motion;
  for (const QString& path : paths) {
    if (SoundTrackLoader::isSoundFile(path)) {
      soundLoader_->open(path);
    } else {
      motion << path;
    }
  }
  if (motion.size() != paths.size()) return openFiles(motion);
  if (paths.isEmpty()) return;
  if (loader_.isBusy()) {
    statusBar()->showMessage(tr("Still reading the previous files; try again in a moment"), 4000);
    return;
  }
  batchErrors_.clear();
  batchFailedFiles_.clear();
  if (!progress_) {
    progress_ = new QProgressDialog(this);
    progress_->setWindowTitle(tr("Opening Motion"));
    progress_->setMinimumDuration(400);  // small files open without a flashing dialog
    progress_->setAutoClose(true);
    progress_->setAutoReset(true);
    connect(progress_, &QProgressDialog::canceled, &loader_, &AsyncClipLoader::cancel);
  }
  progress_->setRange(0, static_cast<int>(paths.size()));
  progress_->setValue(0);
  loader_.load(paths);
}

DemoTour* MainWindow::openDemo() {
  DemoFiles demo = findDemoFiles();
  if (demo.paths().isEmpty()) {
    QMessageBox::information(this, tr("No Demo Motion"), demo.explanation);
    return nullptr;
  }
  if (loader_.isBusy() || (workflow_->runningTask() && workflow_->runningTask()->isRunning())) {
    statusBar()->showMessage(tr("Still working on the last step; open the demo in a moment"), 4000);
    return nullptr;
  }
  // The demo is a document of its own: the tour trains on its clips only.
  if (document_.clipCount() > 0 || !document_.fileName().isEmpty()) {
    if (!saveChangesFirst(tr("Open Demo"))) return nullptr;
    project_->newProject();
  }
  delete demoTour_;
  demoTour_ = new DemoTour(std::move(demo), &document_, &loader_, workflow_, this);
  // Each step's message stays until the next replaces it: the last one says what to do.
  connect(demoTour_, &DemoTour::statusMessage, this,
          [this](const QString& message) { statusBar()->showMessage(message); });
  statusBar()->showMessage(demoTour_->files().explanation);
  openFiles(demoTour_->files().paths());
  demoTour_->start();
  return demoTour_;
}

void MainWindow::onClipLoaded(const LoadedClip& clip) {
  const auto add = [this, clip] {
    const int index = document_.addClip(clip);
    recentFiles_->add(QString::fromStdString(clip.clip->sourcePath));
    // A newly opened clip is shown at once, like opening a document anywhere else.
    document_.setActiveClip(index);
  };
  // Of a file cut inside a frame, the complete frames, when the user says so.
  if (!isCutShort(*clip.clip)) return add();
  const QString name = QFileInfo(QString::fromStdString(clip.clip->sourcePath)).fileName();
  askToOpenCutClip(this, clip, add, [this, name] {
    statusBar()->showMessage(tr("Did not open %1 (cut short)").arg(name), 8000);
  });
}

void MainWindow::onBatchFinished() {
  if (progress_) progress_->reset();
  if (batchErrors_.isEmpty()) {
    statusBar()->showMessage(document_.clipCount() == 1
                                 ? tr("1 clip open")
                                 : tr("%1 clips open").arg(document_.clipCount()),
                             4000);
    return;
  }
  const QString message = batchErrors_.join("\n\n");
  // The status bar said "Reading broken.bvh…"; it must not go on saying so after the error.
  statusBar()->showMessage(tr("Could not open %1").arg(batchFailedFiles_.join(", ")), 10000);
  // Window-modal and non-blocking: the editor keeps working behind the message.
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Could Not Open"),
                              batchErrors_.size() == 1
                                  ? tr("This file could not be opened:")
                                  : tr("%1 files could not be opened:").arg(batchErrors_.size()),
                              QMessageBox::Ok, this);
  box->setObjectName("OpenErrorDialog");
  box->setInformativeText(message);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  emit filesFailed(message);
  batchErrors_.clear();
  batchFailedFiles_.clear();
}

void MainWindow::showOpenDialog() {
  QString folder;
  if (!recentFiles().isEmpty()) folder = QFileInfo(recentFiles().front()).absolutePath();
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, tr("Open Motion"), folder,
      tr("Motion or project (*.bvh *.gltf *.glb *.fbx *.dae *.chaoreo);;"
         "BVH motion capture (*.bvh);;Chaoreo project (*.chaoreo);;"
         "glTF, FBX, COLLADA through Assimp (*.gltf *.glb *.fbx *.dae);;All files (*)"));
  openFiles(paths);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (!mime->hasUrls()) return;
  for (const QUrl& url : mime->urls()) {
    if (url.isLocalFile()) {
      event->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (url.isLocalFile()) paths << url.toLocalFile();
  }
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  openFiles(paths);
}

}  // namespace chaoreo
