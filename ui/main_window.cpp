#include "ui/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLayout>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QStatusBar>
#include <QUrl>
#include <algorithm>

#include "core/io/clip_loader.h"
#include "ui/app/app_icon.h"
#include "ui/app/demo_files.h"
#include "ui/app/demo_tour.h"
#include "ui/app/recent_files.h"
#include "ui/app/wheel_needs_focus.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/commands/add_remove_marker_command.h"
#include "ui/commands/change_play_range_command.h"
#include "ui/document/cut_clip_question.h"
#include "ui/document/project_session.h"
#include "ui/editor_menus.h"
#include "ui/export/video_export_action.h"
#include "ui/help/shortcut_sheet.h"
#include "ui/help/user_guide_window.h"
#include "ui/playback/sound_track_clock.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/viewer/viewer_widget.h"
#include "ui/window_settings.h"
#include "ui/workflow/background_task.h"
#include "ui/workflow/grammar_dock.h"
#include "ui/workflow/preview_autoplay.h"
#include "ui/workflow/variation_inspector_dock.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {

MainWindow::MainWindow(Options options) : options_(options), playback_(&document_) {
  setWindowTitle(tr("Chaoreo"));
  setWindowIcon(editorIcon("chaoreo"));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  resize(1440, 900);

  viewer_ = new ViewerWidget(&document_, this);
  setCentralWidget(viewer_);
  workflow_ = new WorkflowController(&document_, this);
  project_ = new ProjectSession(&document_, this);
  // The project keeps the camera: reopened, the dance is seen from where it was left.
  project_->setEditorView(
      {[this] {
         return nlohmann::json{{"camera", cameraPlacementToJson(viewer_->cameraPlacement())}};
       },
       [this](const nlohmann::json& editor) {
         if (!editor.contains("camera")) return;
         if (const auto placement = cameraPlacementFromJson(editor["camera"]))
           viewer_->restoreCamera(*placement);
       }});
  soundLoader_ = new SoundTrackLoader(&document_, this);
  soundClock_ = new SoundTrackClock(&document_, this);
  playback_.setClock(soundClock_);
  actions_ = createEditorActions(this, document_.undoStack());
  actions_.loop->setChecked(playback_.loops());
  connectActions();
  docks_ = createEditorDocks(this, &document_, workflow_, viewer_, &playback_, actions_);
  new PreviewAutoplay(&document_, workflow_, &playback_, this);
  // A new variation brings its views forward.
  connect(&document_, &Document::variationsChanged, this, [this] {
    if (document_.activeVariation() >= 0) docks_.variationInspector->raise();
  });
  recentFiles_ = std::make_unique<RecentFiles>(
      createMenus(this, actions_, workflow_->actions(), docks_, &playback_),
      [this](const QString& path) { openFiles({path}); });
  createToolBars(this, actions_, workflow_->actions());
  createStatusBar();
  // Scrolling over a dock must not change the field under the pointer.
  takeWheelOnlyWhenFocused(this);
  defaultState_ = saveState();

  connect(&loader_, &AsyncClipLoader::clipLoaded, this, &MainWindow::onClipLoaded);
  connect(&loader_, &AsyncClipLoader::loadFailed, this,
          [this](const QString& path, const QString& message) {
            batchErrors_ << message;
            batchFailedFiles_ << QFileInfo(path).fileName();
          });
  connect(&loader_, &AsyncClipLoader::finished, this, &MainWindow::onBatchFinished);
  connect(&loader_, &AsyncClipLoader::progress, this,
          [this](int done, int total, const QString& path) {
            if (progress_) {
              progress_->setMaximum(total);
              progress_->setValue(done);
              if (!path.isEmpty())
                progress_->setLabelText(tr("Reading %1…").arg(QFileInfo(path).fileName()));
            }
            if (!path.isEmpty())
              statusBar()->showMessage(tr("Reading %1…").arg(QFileInfo(path).fileName()));
          });
  connect(&document_, &Document::currentFrameChanged, this, &MainWindow::updateStatus);
  connect(&document_, &Document::activeClipChanged, this, &MainWindow::updateStatus);
  connect(viewer_, &ViewerWidget::jointPicked, this, [this](const JointPick& pick) {
    const int clip =
        pick.character == 0 ? document_.activeClipIndex() : document_.compareClipIndex();
    if (pick.joint < 0 || clip < 0) return statusBar()->clearMessage();
    statusBar()->showMessage(
        tr("Joint: %1")
            .arg(QString::fromStdString(
                document_.clip(clip)
                    .clip->skeleton.joints[static_cast<std::size_t>(pick.joint)]
                    .name)));
  });
  connect(viewer_, &ViewerWidget::renderFailed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("3D view unavailable: %1").arg(message));
  });
  auto showMessage = [this](const QString& message) { statusBar()->showMessage(message, 8000); };
  connect(workflow_, &WorkflowController::statusMessage, this, showMessage);
  connect(project_, &ProjectSession::statusMessage, this, showMessage);
  connect(soundLoader_, &SoundTrackLoader::statusMessage, this, showMessage);
  connect(soundClock_, &SoundTrackClock::statusMessage, this, showMessage);
  connect(&document_, &Document::fileNameChanged, this, &MainWindow::updateTitle);
  connect(&document_, &Document::modifiedChanged, this, &MainWindow::updateTitle);
  // A picked joint's label in the viewer names its grammar state.
  connect(&document_, &Document::modelChanged, this,
          [this] { viewer_->setGrammarModel(document_.sharedModel()); });
  connect(workflow_, &WorkflowController::trainingFinished, this, [this](bool ok) {
    if (ok) docks_.grammar->raise();
  });
  // The layout's minimum was last taken while the docks were being added (1146x794): take it
  // from the finished layout, or a size set before show (a restored geometry, --screenshot
  // --size 1366x768) is held to the stale one.
  layout()->invalidate();
  layout()->activate();
  if (options_.useSettings) restoreWindowSettings(*this);
  updateStatus();
}

MainWindow::~MainWindow() {
  // The docks show document_, a member, but as children they would be deleted by ~QWidget after
  // the members: a Corpus cell still being edited reads its model while the window closes.
  // They go first, while the document is alive.
  for (QDockWidget* dock : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) delete dock;
}

void MainWindow::connectActions() {
  const EditorActions& a = actions_;
  connect(a.newProject, &QAction::triggered, this, [this] {
    if (saveChangesFirst(tr("New Project"))) project_->newProject();
  });
  connect(a.openProject, &QAction::triggered, this, &MainWindow::openProjectDialog);
  connect(a.saveProject, &QAction::triggered, this, [this] { saveProjectDialog(false); });
  connect(a.saveProjectAs, &QAction::triggered, this, [this] { saveProjectDialog(true); });
  connect(a.open, &QAction::triggered, this, &MainWindow::showOpenDialog);
  connect(a.openDemo, &QAction::triggered, this, &MainWindow::openDemo);
  connect(a.openSoundTrack, &QAction::triggered, soundLoader_, &SoundTrackLoader::openDialog);
  connect(a.saveClipAs, &QAction::triggered, this,
          [this] { saveShownClipAsBvh(this, document_, statusReporter()); });
  connect(a.exportClip, &QAction::triggered, this,
          [this] { exportFromDocument(this, document_, false, statusReporter()); });
  connect(a.exportVariation, &QAction::triggered, this,
          [this] { exportFromDocument(this, document_, true, statusReporter()); });
  connect(a.exportVideo, &QAction::triggered, this, [this] {
    exportVideoOfView(this, document_, *viewer_,
                      [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  });
  connect(a.quit, &QAction::triggered, this, &QWidget::close);
  connect(a.addMarker, &QAction::triggered, this, [this] {
    if (document_.frameCount() == 0) return;
    const int frame = docks_.timeline->ruler()->snappedFrame(document_.currentFrame());
    document_.undoStack()->push(new AddRemoveMarkerCommand(
        &document_, {frame, tr("M%1").arg(document_.markers().size() + 1)}));
  });
  connect(a.setInPoint, &QAction::triggered, this, [this] {
    const FrameRange range = document_.playRange();
    const int frame = docks_.timeline->ruler()->snappedFrame(document_.currentFrame());
    document_.undoStack()->push(
        new ChangePlayRangeCommand(&document_, {frame, std::max(frame, range.out)}));
  });
  connect(a.setOutPoint, &QAction::triggered, this, [this] {
    const FrameRange range = document_.playRange();
    const int frame = docks_.timeline->ruler()->snappedFrame(document_.currentFrame());
    document_.undoStack()->push(
        new ChangePlayRangeCommand(&document_, {std::min(frame, range.in), frame}));
  });
  connect(a.clearRange, &QAction::triggered, this, [this] {
    document_.undoStack()->push(
        new ChangePlayRangeCommand(&document_, {0, std::max(document_.frameCount() - 1, 0)}));
  });
  connect(a.playPause, &QAction::triggered, &playback_, &PlaybackController::togglePlay);
  connect(&playback_, &PlaybackController::playingChanged, this, [this](bool playing) {
    actions_.playPause->setText(playing ? tr("&Pause") : tr("&Play"));
    actions_.playPause->setIcon(editorIcon(playing ? "pause" : "play"));
  });
  connect(a.stepBackward, &QAction::triggered, &playback_, &PlaybackController::stepBackward);
  connect(a.stepForward, &QAction::triggered, &playback_, &PlaybackController::stepForward);
  connect(a.goToStart, &QAction::triggered, &playback_, &PlaybackController::goToStart);
  connect(a.goToEnd, &QAction::triggered, &playback_, &PlaybackController::goToEnd);
  connect(a.loop, &QAction::toggled, &playback_, &PlaybackController::setLoop);
  connect(a.frameCharacters, &QAction::triggered, viewer_, &ViewerWidget::frameCharacters);
  const std::pair<QAction*, CameraView> cameraViews[] = {{a.viewFront, CameraView::Front},
                                                         {a.viewSide, CameraView::Side},
                                                         {a.viewTop, CameraView::Top},
                                                         {a.viewAudience, CameraView::Audience}};
  for (const auto& [action, view] : cameraViews) {
    connect(action, &QAction::triggered, viewer_, [this, view] { viewer_->showView(view); });
  }
  connect(a.zoomIn, &QAction::triggered, viewer_, &ViewerWidget::zoomIn);
  connect(a.zoomOut, &QAction::triggered, viewer_, &ViewerWidget::zoomOut);
  connect(a.resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
  connect(a.about, &QAction::triggered, this, &MainWindow::showAbout);
  connect(a.shortcutSheet, &QAction::triggered, this, &MainWindow::showShortcutSheet);
  connect(a.userGuide, &QAction::triggered, this, [this] { UserGuideWindow::showFor(this); });

  // The view toggles mirror the viewer's options both ways.
  auto bindToggle = [this](QAction* action, bool ViewOptions::*field) {
    connect(action, &QAction::toggled, this, [this, field](bool on) {
      ViewOptions options = viewer_->options();
      options.*field = on;
      viewer_->setOptions(options);
    });
  };
  bindToggle(a.followRoot, &ViewOptions::followRoot);
  bindToggle(a.onionSkins, &ViewOptions::onionSkins);
  bindToggle(a.trail, &ViewOptions::showTrail);
  bindToggle(a.sideBySide, &ViewOptions::sideBySide);
  auto showOptions = [this](const ViewOptions& options) {
    const std::pair<QAction*, bool> states[] = {{actions_.followRoot, options.followRoot},
                                                {actions_.onionSkins, options.onionSkins},
                                                {actions_.trail, options.showTrail},
                                                {actions_.sideBySide, options.sideBySide}};
    for (const auto& [action, on] : states) {
      QSignalBlocker block(action);
      action->setChecked(on);
    }
  };
  connect(viewer_, &ViewerWidget::optionsChanged, this, showOptions);
  showOptions(viewer_->options());
  // Shortcuts work whichever dock has focus.
  for (QAction* action : {a.playPause, a.stepBackward, a.stepForward, a.goToStart, a.goToEnd}) {
    action->setShortcutContext(Qt::ApplicationShortcut);
  }
}

void MainWindow::createStatusBar() {
  clipStatus_ = new QLabel(this);
  frameStatus_ = new QLabel(this);
  frameStatus_->setObjectName("FrameStatus");
  statusBar()->addPermanentWidget(clipStatus_);
  statusBar()->addPermanentWidget(frameStatus_);
  statusBar()->showMessage(tr("Ready"), 3000);
}

void MainWindow::updateStatus() {
  const LoadedClip* active = document_.activeClip();
  if (!active) {
    clipStatus_->setText(tr("No clip"));
    frameStatus_->clear();
    updateTitle();
    return;
  }
  clipStatus_->setText(QString::fromStdString(active->clip->name));
  frameStatus_->setText(tr("Frame %1 / %2")
                            .arg(document_.currentFrame())
                            .arg(std::max(document_.frameCount() - 1, 0)));
  updateTitle();
}

// "name[*] — Chaoreo": Qt draws the [*] as the modified mark while the undo stack is not at
// its clean state.
void MainWindow::updateTitle() {
  setWindowTitle(tr("%1[*] — Chaoreo").arg(document_.displayName()));
  setWindowModified(document_.isModified());
}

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

void MainWindow::showShortcutSheet() {
  // One sheet, beside the window: the dancer keeps it open while trying the keys.
  if (auto* open = findChild<ShortcutSheet*>()) {
    open->raise();
    open->activateWindow();
    return;
  }
  auto* sheet = new ShortcutSheet(*menuBar(), this);
  sheet->setAttribute(Qt::WA_DeleteOnClose);
  sheet->show();
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About Chaoreo"),
      tr("<h3>Chaoreo %1</h3>"
         "<p>A choreography editor: it learns the grammar of a dance genre from motion capture "
         "and makes new, chaotic variations of a sequence in the style of the corpus.</p>"
         "<p>After Stuart &amp; Bradley, <i>Learning the Grammar of Dance</i> (1998).</p>"
         "<p>Motion capture from mocap.cs.cmu.edu (NSF EIA-0196217).</p>")
          .arg(QStringLiteral(CHAOREO_VERSION)));
}

void MainWindow::resetLayout() {
  restoreState(defaultState_);
  for (QDockWidget* dock : docks_.all()) dock->show();
}

void MainWindow::saveSettings() {
  if (options_.useSettings) saveWindowSettings(*this);
}

QStringList MainWindow::recentFiles() const {
  return recentFiles_->paths();
}

void MainWindow::setRecentFiles(const QStringList& paths) {
  recentFiles_->setPaths(paths);
}

StatusReporter MainWindow::statusReporter() {
  return [this](const QString& message, int timeoutMs) {
    statusBar()->showMessage(message, timeoutMs);
  };
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (options_.confirmClose && !saveChangesFirst(tr("Unsaved Changes"))) {
    event->ignore();
    return;
  }
  playback_.pause();
  loader_.cancel();
  if (workflow_->runningTask()) {
    workflow_->runningTask()->cancel();
    workflow_->waitForTask();
  }
  saveSettings();
  project_->discardAutosaveOnClose();  // a clean close needs no recovery
  event->accept();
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
