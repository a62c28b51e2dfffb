#include "ui/editor_menus.h"

#include <QActionGroup>
#include <QApplication>
#include <QCoreApplication>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

#include "ui/app/editor_actions.h"
#include "ui/editor_docks.h"
#include "ui/playback/playback_controller.h"
#include "ui/workflow/workflow_actions.h"

namespace chaoreo {
namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("EditorMenus", text);
}
}  // namespace

QMenu* createMenus(QMainWindow* window, const EditorActions& a, const WorkflowActions& w,
                   const EditorDocks& docks, PlaybackController* playback) {
  QMenu* file = window->menuBar()->addMenu(tr("&File"));
  file->addAction(a.newProject);
  file->addAction(a.openProject);
  file->addAction(a.saveProject);
  file->addAction(a.saveProjectAs);
  file->addSeparator();
  file->addAction(a.open);
  QMenu* recent = file->addMenu(tr("Open &Recent"));
  file->addAction(a.openDemo);
  file->addAction(a.openSoundTrack);
  file->addSeparator();
  file->addAction(a.saveClipAs);
  file->addAction(a.exportClip);
  file->addAction(a.exportVariation);
  file->addAction(a.exportVideo);
  file->addSeparator();
  file->addAction(a.quit);

  QMenu* edit = window->menuBar()->addMenu(tr("&Edit"));
  edit->addAction(a.undo);
  edit->addAction(a.redo);
  edit->addSeparator();
  edit->addAction(a.addMarker);
  edit->addAction(a.setInPoint);
  edit->addAction(a.setOutPoint);
  edit->addAction(a.clearRange);

  QMenu* view = window->menuBar()->addMenu(tr("&View"));
  view->addAction(a.frameCharacters);
  view->addAction(a.followRoot);
  QMenu* cameraViews = view->addMenu(tr("&Camera"));
  cameraViews->setObjectName("CameraViewsMenu");
  for (QAction* action : {a.viewFront, a.viewSide, a.viewTop, a.viewAudience}) {
    cameraViews->addAction(action);
  }
  view->addAction(a.zoomIn);
  view->addAction(a.zoomOut);
  view->addSeparator();
  view->addAction(a.onionSkins);
  view->addAction(a.trail);
  view->addAction(a.sideBySide);
  view->addSeparator();
  QMenu* panels = view->addMenu(tr("&Panels"));
  for (QDockWidget* dock : docks.all()) panels->addAction(dock->toggleViewAction());
  view->addAction(a.resetLayout);

  QMenu* grammar = window->menuBar()->addMenu(tr("&Grammar"));
  grammar->addAction(w.trainGrammar);
  grammar->addSeparator();
  grammar->addAction(w.loadModel);
  grammar->addAction(w.saveModel);
  QMenu* variation = window->menuBar()->addMenu(tr("&Variation"));
  variation->addAction(w.generateVariation);
  variation->addSeparator();
  for (QAction* action : {w.selectJarring, w.smooth, w.acceptFills, w.rejectFills}) {
    variation->addAction(action);
  }

  QMenu* play = window->menuBar()->addMenu(tr("&Playback"));
  for (QAction* action :
       {a.playPause, a.stepBackward, a.stepForward, a.goToStart, a.goToEnd, a.loop}) {
    play->addAction(action);
  }
  QMenu* speed = play->addMenu(tr("&Speed"));
  auto* speeds = new QActionGroup(window);
  for (double s : {0.25, 0.5, 0.75, 1.0, 1.5, 2.0}) {
    QAction* action = speed->addAction(QString("%1×").arg(s));
    action->setCheckable(true);
    action->setChecked(s == 1.0);
    speeds->addAction(action);
    QObject::connect(action, &QAction::triggered, playback,
                     [playback, s] { playback->setSpeed(s); });
    QObject::connect(playback, &PlaybackController::speedChanged, action,
                     [action, s](double now) { action->setChecked(now == s); });
  }

  QMenu* help = window->menuBar()->addMenu(tr("&Help"));
  help->addAction(a.shortcutSheet);
  help->addSeparator();
  help->addAction(a.about);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
  return recent;
}

void createToolBars(QMainWindow* window, const EditorActions& a, const WorkflowActions& w) {
  QToolBar* bar = window->addToolBar(tr("Main"));
  bar->setObjectName("MainToolBar");
  bar->setMovable(false);
  bar->setIconSize(QSize(20, 20));
  bar->setToolButtonStyle(Qt::ToolButtonIconOnly);
  for (QAction* action : {a.open, a.saveClipAs}) bar->addAction(action);
  bar->addSeparator();
  for (QAction* action : {a.undo, a.redo}) bar->addAction(action);
  bar->addSeparator();
  for (QAction* action :
       {a.goToStart, a.stepBackward, a.playPause, a.stepForward, a.goToEnd, a.loop}) {
    bar->addAction(action);
  }
  bar->addSeparator();
  for (QAction* action : {a.frameCharacters, a.followRoot, a.onionSkins, a.trail}) {
    bar->addAction(action);
  }
  // The workflow's steps in the order a dancer takes them, as words (they have no icons).
  QToolBar* steps = window->addToolBar(tr("Workflow"));
  steps->setObjectName("WorkflowToolBar");
  steps->setMovable(false);
  steps->setToolButtonStyle(Qt::ToolButtonTextOnly);
  for (QAction* action : {w.trainGrammar, w.generateVariation, w.selectJarring, w.smooth,
                          w.acceptFills, w.rejectFills}) {
    steps->addAction(action);
  }
}

}  // namespace chaoreo
