#pragma once
// Reads motion files (BVH; glTF/GLB, FBX, DAE through Assimp) on a worker thread so the
// window never freezes, reporting each file as it
// finishes. One batch at a time; cancel() stops before the next file (a single file being
// parsed runs to its end, which takes well under a second even for the largest captures).

#include <QFuture>
#include <QObject>
#include <QStringList>
#include <atomic>
#include <memory>

#include "ui/document/loaded_clip.h"

namespace chaoreo {

class AsyncClipLoader : public QObject {
  Q_OBJECT

 public:
  explicit AsyncClipLoader(QObject* parent = nullptr);
  ~AsyncClipLoader() override;  // waits for the worker

  bool isBusy() const { return busy_; }
  // Starts loading; returns false (and does nothing) while a batch is running.
  bool load(const QStringList& paths);
  void cancel();
  // Runs the event loop until the current batch is done (for scripted use: screenshots, tests).
  void waitUntilDone();

 signals:
  void progress(int done, int total, const QString& currentPath);
  void clipLoaded(const chaoreo::LoadedClip& clip);
  // `message` names the file, the line and the problem.
  void loadFailed(const QString& path, const QString& message);
  void finished();

 private:
  QFuture<void> worker_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool busy_ = false;
};

}  // namespace chaoreo
