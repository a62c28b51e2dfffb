// MainWindow's own actions (File, Edit, Playback, View, Help; editor_actions.h) wired to the
// document, the playback, the viewer and the dialogs. The workflow's actions are the
// WorkflowController's (ui/workflow/workflow_actions.h).
#include <QSignalBlocker>
#include <QStatusBar>
#include <algorithm>

#include "ui/app/app_icon.h"
#include "ui/audio/sound_track_loader.h"
#include "ui/commands/add_remove_marker_command.h"
#include "ui/commands/change_play_range_command.h"
#include "ui/document/project_session.h"
#include "ui/export/video_export_action.h"
#include "ui/help/user_guide_window.h"
#include "ui/main_window.h"
#include "ui/timeline/timeline_dock.h"
#include "ui/viewer/viewer_widget.h"

namespace chaoreo {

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
    const PlayRange range = document_.playRange();
    const int frame = docks_.timeline->ruler()->snappedFrame(document_.currentFrame());
    document_.undoStack()->push(
        new ChangePlayRangeCommand(&document_, {frame, std::max(frame, range.out)}));
  });
  connect(a.setOutPoint, &QAction::triggered, this, [this] {
    const PlayRange range = document_.playRange();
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

}  // namespace chaoreo
