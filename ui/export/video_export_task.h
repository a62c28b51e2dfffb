#pragma once
// One Export Video run (render/playblast.h): frames are drawn on the GUI thread, which owns
// the OpenGL contexts, a few at a time from a zero timer, and encoded on the encoder's own
// thread; between batches the event loop runs, so the window repaints and the progress
// dialog's Cancel works. Cancelling leaves nothing on disk and an old file as it was.

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "render/orbit_camera.h"
#include "render/playblast.h"
#include "ui/document/loaded_clip.h"
#include "ui/export/export_task.h"
#include "ui/export/video_export_dialog.h"

class QProgressDialog;
class QWidget;

namespace chaoreo {

struct VideoExportRequest {
  std::vector<LoadedClip> clips;  // shown clips, active first (shared motion, copied extents)
  std::vector<std::optional<glm::vec3>> colors;  // each clip's dancer colour; none: its place's
  double frameTime = 0.0;         // seconds per frame of the first clip, as the editor plays it
  SceneLook look;
  OrbitCamera camera;  // the 3D view's camera
  VideoExportChoice choice;
  QString path;
  QString soundFile;               // the project's sound track; empty for none
  double soundStartSeconds = 0.0;  // time in the sound at the first exported frame
};

class VideoExportTask : public QObject {
  Q_OBJECT

 public:
  // Shows a progress dialog over `dialogParent` (none in tests when null).
  VideoExportTask(QWidget* dialogParent, VideoExportRequest request);
  ~VideoExportTask() override;

  void start();
  void cancel();
  bool isRunning() const { return running_; }
  int framesRendered() const;
  // Runs the event loop until finished() (tests, scripted runs).
  void waitUntilDone();

 signals:
  void progressed(int framesRendered, int frameCount);
  void finished(const chaoreo::ExportOutcome& outcome);

 private:
  void renderSome();
  void end(ExportOutcome outcome);

  QWidget* dialogParent_;
  VideoExportRequest request_;
  std::vector<SceneClip> sceneClips_;
  std::unique_ptr<PlayblastRun> run_;
  QProgressDialog* dialog_ = nullptr;
  QTimer timer_;
  bool running_ = false;
};

// Starts the export; the task deletes itself after `done` ran. The pointer is for tests.
VideoExportTask* startVideoExport(QWidget* parent, VideoExportRequest request,
                                  std::function<void(const ExportOutcome&)> done);

}  // namespace chaoreo
