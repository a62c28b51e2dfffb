#pragma once
// The editor's main window: it owns the Document, the playback controller, the clip loader
// and the workflow controller, and assembles the rest — the 3D viewer in the middle, the docks
// (editor_docks.h), menus and toolbars (editor_menus.h), a status bar, drag and drop of motion
// files, and QSettings (window_settings.h). The flows it starts live beside it: project
// files (ProjectSession), export (export_flow.h), recent files (ui/app/recent_files.h).

#include <QMainWindow>
#include <QStringList>
#include <memory>

#include "ui/app/editor_actions.h"
#include "ui/document/async_clip_loader.h"
#include "ui/document/document.h"
#include "ui/editor_docks.h"
#include "ui/export/export_flow.h"
#include "ui/playback/playback_controller.h"

class QLabel;
class QProgressDialog;

namespace chaoreo {

class DemoTour;
class ProjectSession;
class RecentFiles;
class SoundTrackClock;
class SoundTrackLoader;
class ViewerWidget;
class WorkflowController;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  struct Options {
    // Scripted runs (screenshots, smoke tests, benchmarks) neither read nor write QSettings,
    // so they look the same on every machine and leave the user's settings alone.
    bool useSettings = true;
    // Ask "save the project?" when closing with unsaved edits (the application, not tests).
    bool confirmClose = false;
  };

  explicit MainWindow(Options options);
  MainWindow() : MainWindow(Options{}) {}
  ~MainWindow() override;

  Document* document() { return &document_; }
  PlaybackController* playback() { return &playback_; }
  AsyncClipLoader* loader() { return &loader_; }
  ViewerWidget* viewer() { return viewer_; }
  TimelineDock* timeline() { return docks_.timeline; }
  CorpusBrowserDock* corpusBrowser() { return docks_.corpus; }
  InspectorDock* inspector() { return docks_.inspector; }
  const EditorActions& actions() const { return actions_; }
  WorkflowController* workflow() { return workflow_; }
  ProjectSession* project() { return project_; }
  SoundTrackLoader* soundLoader() { return soundLoader_; }
  GrammarDock* grammarDock() { return docks_.grammar; }
  VariationInspectorDock* variationInspector() { return docks_.variationInspector; }
  AttractorDock* attractorDock() { return docks_.attractor; }
  VariationTrackDock* variationTrackDock() { return docks_.variationTrack; }
  TransitionGraphDock* graphDock() { return docks_.graph; }
  VocabularyDock* vocabularyDock() { return docks_.vocabulary; }
  // File → Open Recent, newest first.
  QStringList recentFiles() const;
  void setRecentFiles(const QStringList& paths);

 public slots:
  // Loads in the background; errors are shown in one dialog when the batch ends.
  void openFiles(const QStringList& paths);
  // Opens the bundled dance (and the extras) as a new document and runs the demo's tour on
  // it: train, generate a variation, select its jarring transitions (demo_tour.h). Asks to save
  // unsaved work first. Returns the running tour, or null when nothing was started.
  DemoTour* openDemo();
  DemoTour* demoTour() const { return demoTour_; }
  void saveSettings();

 signals:
  // Emitted with the error text whenever files fail to open (the dialog shows the same text).
  void filesFailed(const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void connectActions();
  void createStatusBar();
  void resetLayout();
  void showOpenDialog();
  StatusReporter statusReporter();
  void openProjectDialog();
  // Asks "save the changes?" (Save, Discard, Cancel) if there are any; false on Cancel or a
  // failed save, when the caller must keep the document as it is.
  bool saveChangesFirst(const QString& title);
  // Opens a project and lists it under Open Recent; errors are shown by the ProjectSession.
  void openProject(const QString& path);
  static bool isProjectFile(const QString& path);
  bool saveProjectDialog(bool askForPath);
  void updateTitle();
  void showShortcutSheet();
  void showAbout();
  void updateStatus();
  void onClipLoaded(const LoadedClip& clip);
  void onBatchFinished();

  Options options_;
  Document document_;
  PlaybackController playback_;
  AsyncClipLoader loader_;
  EditorActions actions_;
  ViewerWidget* viewer_ = nullptr;
  WorkflowController* workflow_ = nullptr;
  ProjectSession* project_ = nullptr;
  EditorDocks docks_;
  std::unique_ptr<RecentFiles> recentFiles_;
  SoundTrackLoader* soundLoader_ = nullptr;
  SoundTrackClock* soundClock_ = nullptr;  // playback's clock: the music's, or the timer's
  QLabel* frameStatus_ = nullptr;
  QLabel* clipStatus_ = nullptr;
  QProgressDialog* progress_ = nullptr;
  QStringList batchErrors_;
  QStringList batchFailedFiles_;  // file names, for the status bar
  QByteArray defaultState_;
  DemoTour* demoTour_ = nullptr;  // the latest demo's tour (a child of the window)
};

}  // namespace chaoreo
