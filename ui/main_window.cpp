#include "ui/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QLayout>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>
#include <algorithm>

#include "ui/app/app_icon.h"
#include "ui/app/recent_files.h"
#include "ui/app/wheel_needs_focus.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/document/project_session.h"
#include "ui/editor_menus.h"
#include "ui/help/shortcut_sheet.h"
#include "ui/playback/sound_track_clock.h"
#include "ui/viewer/viewer_widget.h"
#include "ui/window_settings.h"
#include "ui/workflow/background_task.h"
#include "ui/workflow/grammar_dock.h"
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

}  // namespace chaoreo
