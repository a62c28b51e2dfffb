#pragma once
// The editor's main window: the 3D viewer in the middle, one dock per tool around it (corpus
// browser, inspector, timeline; later: attractor, transition graph), menus, a toolbar with
// the standard shortcuts, a status bar, drag and drop of BVH files, and QSettings for the
// layout, recent files and display options.

#include <QMainWindow>
#include <QStringList>

#include "ui/app/editor_actions.h"
#include "ui/document/clip_loader.h"
#include "ui/document/document.h"
#include "ui/playback/playback_controller.h"

class QLabel;
class QMenu;
class QProgressDialog;

namespace chaoreo {

class AttractorDock;
class CorpusBrowserDock;
class GrammarDock;
class InspectorDock;
class ProjectSession;
class SoundTrackClock;
class SoundTrackLoader;
class TimelineDock;
class TransitionGraphDock;
class VariationInspectorDock;
class VariationTrackDock;
class ViewerWidget;
class VocabularyDock;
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
  ClipLoader* loader() { return &loader_; }
  ViewerWidget* viewer() { return viewer_; }
  TimelineDock* timeline() { return timeline_; }
  CorpusBrowserDock* corpusBrowser() { return corpus_; }
  InspectorDock* inspector() { return inspector_; }
  const EditorActions& actions() const { return actions_; }
  WorkflowController* workflow() { return workflow_; }
  ProjectSession* project() { return project_; }
  SoundTrackLoader* soundLoader() { return soundLoader_; }
  GrammarDock* grammarDock() { return grammarDock_; }
  VariationInspectorDock* variationInspector() { return variationInspector_; }
  AttractorDock* attractorDock() { return attractorDock_; }
  VariationTrackDock* variationTrackDock() { return variationTrack_; }
  TransitionGraphDock* graphDock() { return graphDock_; }
  VocabularyDock* vocabularyDock() { return vocabularyDock_; }
  QStringList recentFiles() const { return recentFiles_; }

 public slots:
  // Loads in the background; errors are shown in one dialog when the batch ends.
  void openFiles(const QStringList& paths);
  void openDemo();
  void saveSettings();

 signals:
  // Emitted with the error text whenever files fail to open (the dialog shows the same text).
  void filesFailed(const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void createToolBar();
  void createDocks();
  void createStatusBar();
  void restoreSettings();
  void resetLayout();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void showOpenDialog();
  void saveClipAs();
  // File -> Export: the shown clip, or the active variation as it plays.
  void showExportDialog(bool variation);
  void openProjectDialog();
  // Asks "save the changes?" (Save, Discard, Cancel) if there are any; false on Cancel or a
  // failed save, when the caller must keep the document as it is.
  bool saveChangesFirst(const QString& title);
  // Opens a project and lists it under Open Recent; errors are shown by the ProjectSession.
  void openProject(const QString& path);
  static bool isProjectFile(const QString& path);
  bool saveProjectDialog(bool askForPath);
  void updateTitle();
  void showAbout();
  void updateStatus();
  void onClipLoaded(const LoadedClip& clip);
  void onBatchFinished();

  Options options_;
  Document document_;
  PlaybackController playback_;
  ClipLoader loader_;
  EditorActions actions_;
  ViewerWidget* viewer_ = nullptr;
  CorpusBrowserDock* corpus_ = nullptr;
  InspectorDock* inspector_ = nullptr;
  TimelineDock* timeline_ = nullptr;
  WorkflowController* workflow_ = nullptr;
  ProjectSession* project_ = nullptr;
  SoundTrackLoader* soundLoader_ = nullptr;
  SoundTrackClock* soundClock_ = nullptr;  // playback's clock: the music's, or the timer's
  GrammarDock* grammarDock_ = nullptr;
  VariationInspectorDock* variationInspector_ = nullptr;
  AttractorDock* attractorDock_ = nullptr;
  VariationTrackDock* variationTrack_ = nullptr;
  TransitionGraphDock* graphDock_ = nullptr;
  VocabularyDock* vocabularyDock_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QLabel* frameStatus_ = nullptr;
  QLabel* clipStatus_ = nullptr;
  QProgressDialog* progress_ = nullptr;
  QStringList recentFiles_;
  QStringList batchErrors_;
  QByteArray defaultState_;
};

}  // namespace chaoreo
