#include "ui/document/async_clip_loader.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include "core/io/clip_loader.h"
#include "core/io/file_error.h"

namespace chaoreo {

AsyncClipLoader::AsyncClipLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<chaoreo::LoadedClip>("chaoreo::LoadedClip");
}

AsyncClipLoader::~AsyncClipLoader() {
  cancel();
  worker_.waitForFinished();
}

void AsyncClipLoader::cancel() {
  if (cancel_) cancel_->store(true);
}

bool AsyncClipLoader::load(const QStringList& paths) {
  if (busy_ || paths.isEmpty()) return false;
  busy_ = true;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  auto cancelled = cancel_;
  // Results travel back as queued calls on this object: dropped if it is gone.
  worker_ = QtConcurrent::run([this, paths, cancelled] {
    const int total = static_cast<int>(paths.size());
    for (int i = 0; i < total && !cancelled->load(); ++i) {
      const QString path = paths[i];
      QMetaObject::invokeMethod(
          this, [this, i, total, path] { emit progress(i, total, path); }, Qt::QueuedConnection);
      QString error;
      LoadedClip loaded;
      try {
        if (!QFileInfo(path).isFile()) throw FileError(path.toStdString(), 0, "no such file");
        // BVH, or Assimp by extension. Of a file cut inside a frame, the complete frames:
        // the window asks before opening them (cut_clip_question.h).
        ClipLoadOptions options;
        options.keepCompleteFrames = true;
        loaded = makeLoadedClip(loadClip(path.toStdString(), options));
      } catch (const std::exception& e) {
        // Anything a reader throws (FileError, bad_alloc on absurd sizes) becomes a message.
        error = QString::fromStdString(e.what());
      }
      QMetaObject::invokeMethod(
          this,
          [this, path, error, loaded] {
            if (error.isEmpty()) {
              emit clipLoaded(loaded);
            } else {
              emit loadFailed(path, error);
            }
          },
          Qt::QueuedConnection);
    }
    QMetaObject::invokeMethod(
        this,
        [this, total] {
          busy_ = false;
          emit progress(total, total, QString());
          emit finished();
        },
        Qt::QueuedConnection);
  });
  return true;
}

void AsyncClipLoader::waitUntilDone() {
  if (!busy_) return;
  QEventLoop loop;
  connect(this, &AsyncClipLoader::finished, &loop, &QEventLoop::quit);
  loop.exec();
}

}  // namespace chaoreo
