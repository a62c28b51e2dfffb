#include "ui/main_window.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <QUrl>
#include <algorithm>

#include "core/io/bvh_writer.h"
#include "ui/app/app_icon.h"
#include "ui/app/demo_files.h"
#include "ui/app/dock_scrolling.h"
#include "ui/app/wheel_needs_focus.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/commands/add_remove_marker_command.h"
#include "ui/commands/change_play_range_command.h"
#include "ui/corpus/corpus_browser_dock.h"
#include "ui/document/project_session.h"
#include "ui/export/export_dialog.h"
#include "ui/export/export_task.h"
#include "ui/export/video_export_action.h"
#include "ui/graph/transition_graph_dock.h"
#include "ui/inspector/inspector_dock.h"
#include "ui/playback/sound_track_clock.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/viewer/viewer_widget.h"
#include "ui/vocabulary/vocabulary_dock.h"
#include "ui/workflow/attractor_dock.h"
#include "ui/workflow/background_task.h"
#include "ui/workflow/grammar_dock.h"
#include "ui/workflow/variation_inspector_dock.h"
#include "ui/workflow/variation_track_dock.h"
#include "ui/workflow/workflow_controller.h"

namespace chaoreo {
namespace {

constexpr int kMaxRecentFiles = 10;

QAction* makeAction(QObject* parent, const QString& text, const QString& icon,
                    const QKeySequence& shortcut, const QString& tip = {}) {
  auto* action = new QAction(editorIcon(icon), text, parent);
  if (!shortcut.isEmpty()) action->setShortcut(shortcut);
  const QString shortcutText = shortcut.toString(QKeySequence::NativeText);
  action->setToolTip(shortcutText.isEmpty()
                         ? (tip.isEmpty() ? text : tip)
                         : QString("%1 (%2)").arg(tip.isEmpty() ? text : tip, shortcutText));
  return action;
}

}  // namespace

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
  soundLoader_ = new SoundTrackLoader(&document_, this);
  soundClock_ = new SoundTrackClock(&document_, this);
  playback_.setClock(soundClock_);
  createActions();
  createDocks();
  createMenus();
  createToolBar();
  createStatusBar();
  // Scrolling over a dock must not change the field under the pointer.
  takeWheelOnlyWhenFocused(this);
  defaultState_ = saveState();

  connect(&loader_, &ClipLoader::clipLoaded, this, &MainWindow::onClipLoaded);
  connect(&loader_, &ClipLoader::loadFailed, this,
          [this](const QString&, const QString& message) { batchErrors_ << message; });
  connect(&loader_, &ClipLoader::finished, this, &MainWindow::onBatchFinished);
  connect(&loader_, &ClipLoader::progress, this, [this](int done, int total, const QString& path) {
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
    if (ok) grammarDock_->raise();
  });
  if (options_.useSettings) restoreSettings();
  updateStatus();
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions() {
  EditorActions& a = actions_;
  a.newProject = makeAction(this, tr("&New Project"), "", QKeySequence::New);
  a.openProject = makeAction(this, tr("Open &Project…"), "", Qt::CTRL | Qt::SHIFT | Qt::Key_O,
                             tr("Open a Chaoreo project"));
  a.saveProject =
      makeAction(this, tr("&Save Project"), "save", QKeySequence::Save, tr("Save the project"));
  a.saveProjectAs = makeAction(this, tr("Save Project &As…"), "", Qt::CTRL | Qt::SHIFT | Qt::Key_S);
  a.open = makeAction(this, tr("&Open…"), "open", QKeySequence::Open, tr("Open BVH motion files"));
  a.openDemo = makeAction(this, tr("Open &Demo Clips"), "demo", {});
  a.saveClipAs =
      makeAction(this, tr("Save Clip As &BVH…"), "", {}, tr("Save the shown clip as a BVH file"));
  a.exportClip = makeAction(this, tr("&Export Clip…"), "", Qt::CTRL | Qt::Key_E,
                            tr("Export the shown clip as BVH or glTF"));
  a.exportVariation =
      makeAction(this, tr("Export &Variation…"), "", Qt::CTRL | Qt::SHIFT | Qt::Key_E,
                 tr("Export the active variation, with its accepted fills"));
  a.exportVideo = makeAction(this, tr("Export Vi&deo…"), "", {},
                             tr("Render the 3D view to an MP4 video to share"));
  a.quit = makeAction(this, tr("&Quit"), "", QKeySequence::Quit);
  a.undo = document_.undoStack()->createUndoAction(this, tr("&Undo"));
  a.undo->setIcon(editorIcon("undo"));
  a.undo->setShortcut(QKeySequence::Undo);
  a.redo = document_.undoStack()->createRedoAction(this, tr("&Redo"));
  a.redo->setIcon(editorIcon("redo"));
  // Not QKeySequence::Redo: on Linux it holds Ctrl+Shift+Z too, and a duplicate is ambiguous.
  a.redo->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  a.addMarker =
      makeAction(this, tr("Add &Marker"), "marker", Qt::Key_M, tr("Add a marker at the playhead"));
  a.setInPoint =
      makeAction(this, tr("Set &In Point"), "in-point", Qt::Key_I, tr("Start the play range here"));
  a.setOutPoint =
      makeAction(this, tr("Set &Out Point"), "out-point", Qt::Key_O, tr("End the play range here"));
  a.clearRange = makeAction(this, tr("&Clear In/Out Range"), "", Qt::ALT | Qt::Key_X);
  a.playPause = makeAction(this, tr("&Play"), "play", Qt::Key_Space, tr("Play / pause"));
  a.stepBackward =
      makeAction(this, tr("Step &Back"), "step-back", Qt::Key_Left, tr("Previous frame"));
  a.stepForward =
      makeAction(this, tr("Step &Forward"), "step-forward", Qt::Key_Right, tr("Next frame"));
  a.goToStart =
      makeAction(this, tr("Go to &Start"), "to-start", Qt::Key_Home, tr("Go to the in point"));
  a.goToEnd = makeAction(this, tr("Go to &End"), "to-end", Qt::Key_End, tr("Go to the out point"));
  a.loop = makeAction(this, tr("&Loop"), "loop", Qt::Key_L, tr("Loop over the in/out range"));
  a.loop->setCheckable(true);
  a.loop->setChecked(playback_.loops());
  a.frameCharacters = makeAction(this, tr("&Frame Characters"), "frame", Qt::Key_F,
                                 tr("Point the camera at the dancers"));
  a.followRoot =
      makeAction(this, tr("Follow &Root"), "follow", Qt::Key_R, tr("Camera follows the dancer"));
  a.followRoot->setCheckable(true);
  a.onionSkins = makeAction(this, tr("&Onion Skins"), "onion", Qt::Key_K,
                            tr("Ghosts of the postures before and after"));
  a.onionSkins->setCheckable(true);
  a.trail =
      makeAction(this, tr("Root &Trail"), "trail", Qt::Key_T, tr("The dancer's path on the floor"));
  a.trail->setCheckable(true);
  a.sideBySide = makeAction(this, tr("Compared Clip &Beside"), "", Qt::Key_B);
  a.sideBySide->setCheckable(true);
  a.zoomIn = makeAction(this, tr("Zoom &In"), "", QKeySequence::ZoomIn);
  a.zoomOut = makeAction(this, tr("Zoom O&ut"), "", QKeySequence::ZoomOut);
  a.resetLayout = makeAction(this, tr("Reset &Layout"), "", {});
  a.about = makeAction(this, tr("&About Chaoreo"), "", {});

  connect(a.newProject, &QAction::triggered, this, [this] {
    if (saveChangesFirst(tr("New Project"))) project_->newProject();
  });
  connect(a.openProject, &QAction::triggered, this, &MainWindow::openProjectDialog);
  connect(a.saveProject, &QAction::triggered, this, [this] { saveProjectDialog(false); });
  connect(a.saveProjectAs, &QAction::triggered, this, [this] { saveProjectDialog(true); });
  connect(a.open, &QAction::triggered, this, &MainWindow::showOpenDialog);
  connect(a.openDemo, &QAction::triggered, this, &MainWindow::openDemo);
  connect(a.saveClipAs, &QAction::triggered, this, &MainWindow::saveClipAs);
  connect(a.exportClip, &QAction::triggered, this, [this] { showExportDialog(false); });
  connect(a.exportVariation, &QAction::triggered, this, [this] { showExportDialog(true); });
  connect(a.exportVideo, &QAction::triggered, this, [this] {
    exportVideoOfView(this, document_, *viewer_,
                      [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  });
  connect(a.quit, &QAction::triggered, this, &QWidget::close);
  connect(a.addMarker, &QAction::triggered, this, [this] {
    if (document_.frameCount() == 0) return;
    const int frame = timeline_->ruler()->snappedFrame(document_.currentFrame());
    document_.undoStack()->push(new AddRemoveMarkerCommand(
        &document_, {frame, tr("M%1").arg(document_.markers().size() + 1)}));
  });
  connect(a.setInPoint, &QAction::triggered, this, [this] {
    const FrameRange range = document_.playRange();
    const int frame = timeline_->ruler()->snappedFrame(document_.currentFrame());
    document_.undoStack()->push(
        new ChangePlayRangeCommand(&document_, {frame, std::max(frame, range.out)}));
  });
  connect(a.setOutPoint, &QAction::triggered, this, [this] {
    const FrameRange range = document_.playRange();
    const int frame = timeline_->ruler()->snappedFrame(document_.currentFrame());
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
  connect(a.zoomIn, &QAction::triggered, viewer_, &ViewerWidget::zoomIn);
  connect(a.zoomOut, &QAction::triggered, viewer_, &ViewerWidget::zoomOut);
  connect(a.resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
  connect(a.about, &QAction::triggered, this, &MainWindow::showAbout);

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

void MainWindow::createDocks() {
  corpus_ = new CorpusBrowserDock(&document_, actions_.open, this);
  addDockWidget(Qt::LeftDockWidgetArea, corpus_);
  inspector_ = new InspectorDock(&document_, viewer_, this);
  addDockWidget(Qt::RightDockWidgetArea, inspector_);
  timeline_ = new TimelineDock(&document_, &playback_, actions_, this);
  addDockWidget(Qt::BottomDockWidgetArea, timeline_);
  // The timeline spans the full width under the side docks, as in animation tools.
  setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
  grammarDock_ = new GrammarDock(&document_, workflow_, this);
  addDockWidget(Qt::LeftDockWidgetArea, grammarDock_);
  tabifyDockWidget(corpus_, grammarDock_);
  vocabularyDock_ = new VocabularyDock(&document_, workflow_, this);
  addDockWidget(Qt::LeftDockWidgetArea, vocabularyDock_);
  tabifyDockWidget(grammarDock_, vocabularyDock_);
  corpus_->raise();
  // Right: the inspectors above, the attractor and the transition graph below them.
  attractorDock_ = new AttractorDock(&document_, workflow_, this);
  addDockWidget(Qt::RightDockWidgetArea, attractorDock_, Qt::Vertical);
  variationInspector_ = new VariationInspectorDock(&document_, workflow_, this);
  tabifyDockWidget(inspector_, variationInspector_);
  graphDock_ = new TransitionGraphDock(&document_, this);
  tabifyDockWidget(attractorDock_, graphDock_);
  attractorDock_->raise();
  inspector_->raise();
  variationTrack_ = new VariationTrackDock(&document_, workflow_, this);
  addDockWidget(Qt::BottomDockWidgetArea, variationTrack_);
  splitDockWidget(timeline_, variationTrack_, Qt::Vertical);
  // Tall panels scroll, so the window fits a 1366x768 laptop.
  letDocksScroll(this);
  resizeDocks({corpus_, inspector_}, {420, 360}, Qt::Horizontal);
  // A new variation brings its views forward.
  connect(&document_, &Document::variationsChanged, this, [this] {
    if (document_.activeVariation() >= 0) variationInspector_->raise();
  });
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(actions_.newProject);
  file->addAction(actions_.openProject);
  file->addAction(actions_.saveProject);
  file->addAction(actions_.saveProjectAs);
  file->addSeparator();
  file->addAction(actions_.open);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(actions_.openDemo);
  QAction* openSound =
      file->addAction(tr("Open &Sound Track…"), soundLoader_, &SoundTrackLoader::openDialog);
  openSound->setObjectName("openSoundTrack");
  openSound->setStatusTip(
      tr("Music for the project: its waveform, beats and counts on the timeline"));
  file->addSeparator();
  file->addAction(actions_.saveClipAs);
  file->addAction(actions_.exportClip);
  file->addAction(actions_.exportVariation);
  file->addAction(actions_.exportVideo);
  file->addSeparator();
  file->addAction(actions_.quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(actions_.undo);
  edit->addAction(actions_.redo);
  edit->addSeparator();
  edit->addAction(actions_.addMarker);
  edit->addAction(actions_.setInPoint);
  edit->addAction(actions_.setOutPoint);
  edit->addAction(actions_.clearRange);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewMenu_->addAction(actions_.frameCharacters);
  viewMenu_->addAction(actions_.followRoot);
  viewMenu_->addAction(actions_.zoomIn);
  viewMenu_->addAction(actions_.zoomOut);
  viewMenu_->addSeparator();
  viewMenu_->addAction(actions_.onionSkins);
  viewMenu_->addAction(actions_.trail);
  viewMenu_->addAction(actions_.sideBySide);
  viewMenu_->addSeparator();
  QMenu* panels = viewMenu_->addMenu(tr("&Panels"));
  for (QDockWidget* dock : std::initializer_list<QDockWidget*>{
           corpus_, inspector_, timeline_, grammarDock_, variationInspector_, attractorDock_,
           graphDock_, vocabularyDock_, variationTrack_}) {
    panels->addAction(dock->toggleViewAction());
  }
  viewMenu_->addAction(actions_.resetLayout);

  const WorkflowActions& w = workflow_->actions();
  QMenu* grammar = menuBar()->addMenu(tr("&Grammar"));
  grammar->addAction(w.trainGrammar);
  grammar->addSeparator();
  grammar->addAction(w.loadModel);
  grammar->addAction(w.saveModel);
  QMenu* variation = menuBar()->addMenu(tr("&Variation"));
  variation->addAction(w.generateVariation);
  variation->addSeparator();
  for (QAction* action : {w.selectJarring, w.smooth, w.acceptFills, w.rejectFills}) {
    variation->addAction(action);
  }

  QMenu* play = menuBar()->addMenu(tr("&Playback"));
  for (QAction* action : {actions_.playPause, actions_.stepBackward, actions_.stepForward,
                          actions_.goToStart, actions_.goToEnd, actions_.loop}) {
    play->addAction(action);
  }
  QMenu* speed = play->addMenu(tr("&Speed"));
  auto* speeds = new QActionGroup(this);
  for (double s : {0.25, 0.5, 0.75, 1.0, 1.5, 2.0}) {
    QAction* action = speed->addAction(QString("%1×").arg(s));
    action->setCheckable(true);
    action->setChecked(s == 1.0);
    speeds->addAction(action);
    connect(action, &QAction::triggered, &playback_, [this, s] { playback_.setSpeed(s); });
    connect(&playback_, &PlaybackController::speedChanged, action,
            [action, s](double now) { action->setChecked(now == s); });
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(actions_.about);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
  rebuildRecentMenu();
}

void MainWindow::createToolBar() {
  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("MainToolBar");
  bar->setMovable(false);
  bar->setIconSize(QSize(20, 20));
  bar->setToolButtonStyle(Qt::ToolButtonIconOnly);
  for (QAction* action : {actions_.open, actions_.saveClipAs}) bar->addAction(action);
  bar->addSeparator();
  for (QAction* action : {actions_.undo, actions_.redo}) bar->addAction(action);
  bar->addSeparator();
  for (QAction* action : {actions_.goToStart, actions_.stepBackward, actions_.playPause,
                          actions_.stepForward, actions_.goToEnd, actions_.loop}) {
    bar->addAction(action);
  }
  bar->addSeparator();
  for (QAction* action :
       {actions_.frameCharacters, actions_.followRoot, actions_.onionSkins, actions_.trail}) {
    bar->addAction(action);
  }
  // The workflow's steps in the order a dancer takes them, as words (they have no icons).
  QToolBar* steps = addToolBar(tr("Workflow"));
  steps->setObjectName("WorkflowToolBar");
  steps->setMovable(false);
  steps->setToolButtonStyle(Qt::ToolButtonTextOnly);
  const WorkflowActions& w = workflow_->actions();
  for (QAction* action : {w.trainGrammar, w.generateVariation, w.selectJarring, w.smooth,
                          w.acceptFills, w.rejectFills}) {
    steps->addAction(action);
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
  if (project_->open(path)) addRecentFile(document_.fileName());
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
  addRecentFile(document_.fileName());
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
  if (!progress_) {
    progress_ = new QProgressDialog(this);
    progress_->setWindowTitle(tr("Opening Motion"));
    progress_->setMinimumDuration(400);  // small files open without a flashing dialog
    progress_->setAutoClose(true);
    progress_->setAutoReset(true);
    connect(progress_, &QProgressDialog::canceled, &loader_, &ClipLoader::cancel);
  }
  progress_->setRange(0, static_cast<int>(paths.size()));
  progress_->setValue(0);
  loader_.load(paths);
}

void MainWindow::openDemo() {
  const DemoFiles demo = findDemoFiles();
  if (demo.paths.isEmpty()) {
    QMessageBox::information(this, tr("No Demo Motion"), demo.explanation);
    return;
  }
  statusBar()->showMessage(demo.explanation, 8000);
  openFiles(demo.paths);
}

void MainWindow::onClipLoaded(const LoadedClip& clip) {
  const int index = document_.addClip(clip);
  addRecentFile(QString::fromStdString(clip.clip->sourcePath));
  // A newly opened clip is shown at once, like opening a document anywhere else.
  document_.setActiveClip(index);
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
}

void MainWindow::showOpenDialog() {
  QString folder;
  if (!recentFiles_.isEmpty()) folder = QFileInfo(recentFiles_.front()).absolutePath();
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, tr("Open Motion"), folder,
      tr("Motion or project (*.bvh *.gltf *.glb *.fbx *.dae *.chaoreo);;"
         "BVH motion capture (*.bvh);;Chaoreo project (*.chaoreo);;"
         "glTF, FBX, COLLADA through Assimp (*.gltf *.glb *.fbx *.dae);;All files (*)"));
  openFiles(paths);
}

void MainWindow::saveClipAs() {
  const LoadedClip* active = document_.activeClip();
  if (!active) return;
  const QString suggestion = QString::fromStdString(active->clip->name) + ".bvh";
  const QString path = QFileDialog::getSaveFileName(this, tr("Save Clip As BVH"), suggestion,
                                                    tr("BVH motion capture (*.bvh)"));
  if (path.isEmpty()) return;
  try {
    saveBvh(path.toStdString(), *active->clip);
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
  } catch (const std::exception& error) {
    QMessageBox::warning(this, tr("Could Not Save"), QString::fromStdString(error.what()));
  }
}

void MainWindow::showExportDialog(bool variation) {
  std::shared_ptr<const Clip> clip;
  ExportDialog::ClipFacts facts;
  if (variation) {
    if (document_.activeVariation() < 0) {
      QMessageBox::information(this, tr("Export Variation"),
                               tr("Generate a variation first (Variation → Generate)."));
      return;
    }
    clip = document_.playedVariation(document_.activeVariation());
    facts.name = QString::fromStdString(clip->name);
    facts.playRange = {0, clip->motion.frameCount() - 1};  // the timeline's range is the clip's
  } else {
    const LoadedClip* active = document_.activeClip();
    if (!active) {
      QMessageBox::information(this, tr("Export Clip"), tr("Open a clip first."));
      return;
    }
    clip = active->clip;
    facts.name = QString::fromStdString(clip->name);
    facts.playRange = document_.playRange();
  }
  facts.frameCount = clip->motion.frameCount();
  facts.framesPerSecond = clip->motion.frameTime() > 0.0 ? 1.0 / clip->motion.frameTime() : 0.0;
  facts.folder = QSettings().value("export/folder").toString();
  ExportDialog dialog(facts, this);
  if (dialog.exec() != QDialog::Accepted) return;
  const QString path = dialog.path();
  QSettings().setValue("export/folder", QFileInfo(path).absolutePath());
  startExport(this, clip, path, dialog.options(), [this, path](const ExportOutcome& outcome) {
    if (outcome.cancelled) {
      statusBar()->showMessage(tr("Export cancelled; nothing was written"), 4000);
    } else if (!outcome.error.isEmpty()) {
      QMessageBox::warning(this, tr("Could Not Export"), outcome.error);
    } else {
      statusBar()->showMessage(outcome.summary, 6000);
    }
  });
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

void MainWindow::addRecentFile(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recentFiles_.removeAll(absolute);
  recentFiles_.prepend(absolute);
  while (recentFiles_.size() > kMaxRecentFiles) recentFiles_.removeLast();
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  for (int i = 0; i < recentFiles_.size(); ++i) {
    const QString path = recentFiles_[i];
    QAction* action =
        recentMenu_->addAction(QString("&%1  %2").arg(i + 1).arg(QFileInfo(path).fileName()), this,
                               [this, path] { openFiles({path}); });
    action->setToolTip(path);
  }
  if (recentFiles_.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
  recentMenu_->addSeparator();
  recentMenu_
      ->addAction(tr("Clear List"), this,
                  [this] {
                    recentFiles_.clear();
                    rebuildRecentMenu();
                  })
      ->setEnabled(!recentFiles_.isEmpty());
}

void MainWindow::resetLayout() {
  restoreState(defaultState_);
  for (QDockWidget* dock : std::initializer_list<QDockWidget*>{
           corpus_, inspector_, timeline_, grammarDock_, variationInspector_, attractorDock_,
           graphDock_, vocabularyDock_, variationTrack_}) {
    dock->show();
  }
}

void MainWindow::saveSettings() {
  if (!options_.useSettings) return;
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  settings.setValue("recentFiles", recentFiles_);
  const ViewOptions& view = viewer_->options();
  settings.setValue("view/onionSkins", view.onionSkins);
  settings.setValue("view/onionCount", view.onionCount);
  settings.setValue("view/onionStep", view.onionStep);
  settings.setValue("view/showTrail", view.showTrail);
  settings.setValue("view/followRoot", view.followRoot);
  settings.setValue("view/sideBySide", view.sideBySide);
  settings.setValue("view/showGrid", view.showGrid);
  settings.setValue("view/showShadows", view.showShadows);
  settings.setValue("playback/speed", playback_.speed());
  settings.setValue("playback/loop", playback_.loops());
  settings.setValue("timeline/counts", timeline_->ruler()->showsCounts());
  settings.setValue("timeline/tempo", timeline_->ruler()->tempo());
  settings.sync();
}

void MainWindow::restoreSettings() {
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  recentFiles_ = settings.value("recentFiles").toStringList();
  rebuildRecentMenu();
  ViewOptions view;
  view.onionSkins = settings.value("view/onionSkins", view.onionSkins).toBool();
  view.onionCount = settings.value("view/onionCount", view.onionCount).toInt();
  view.onionStep = settings.value("view/onionStep", view.onionStep).toInt();
  view.showTrail = settings.value("view/showTrail", view.showTrail).toBool();
  view.followRoot = settings.value("view/followRoot", view.followRoot).toBool();
  view.sideBySide = settings.value("view/sideBySide", view.sideBySide).toBool();
  view.showGrid = settings.value("view/showGrid", view.showGrid).toBool();
  view.showShadows = settings.value("view/showShadows", view.showShadows).toBool();
  viewer_->setOptions(view);
  playback_.setSpeed(settings.value("playback/speed", 1.0).toDouble());
  actions_.loop->setChecked(settings.value("playback/loop", true).toBool());
  timeline_->ruler()->setTempo(settings.value("timeline/tempo", 120.0).toDouble());
  timeline_->ruler()->setShowCounts(settings.value("timeline/counts", false).toBool());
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
