#pragma once
// The demo's first minute, so a new user sees the whole loop before touching anything: open
// the bundled dance (and the extras, left out of training), train a grammar on the dance off
// the GUI thread, generate a variation of it and select its jarring transitions. The next
// thing to do is press Smooth. Each step starts when the one before has ended (queued, so the
// finished job is never replaced while it is still reporting); the timings say how long the
// user waited for each.

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include "ui/app/demo_files.h"

namespace chaoreo {

class AsyncClipLoader;
class Document;
class WorkflowController;

class DemoTour : public QObject {
  Q_OBJECT

 public:
  struct Timings {
    qint64 openMs = -1;      // reading the files
    qint64 trainMs = -1;     // training the grammar
    qint64 generateMs = -1;  // generating the variation
    qint64 totalMs = -1;     // from start() to ready
  };

  DemoTour(DemoFiles files, Document* document, AsyncClipLoader* loader,
           WorkflowController* workflow, QObject* parent);

  const DemoFiles& files() const { return files_; }
  // Call right after handing files().paths() to the loader: the tour goes on when it is done.
  void start();
  bool isDone() const { return done_; }
  bool isReady() const { return ready_; }
  const Timings& timings() const { return timings_; }
  const QString& message() const { return message_; }

 signals:
  void statusMessage(const QString& message);
  // ready: the variation is shown with its jarring transitions selected; otherwise `message`
  // says which step failed (the step itself has told the user why, as it would anyway).
  void finished(bool ready, const QString& message);

 private:
  void onFilesRead();
  void onTrained(bool ok);
  void onGenerated(bool cancelled, const QString& error);
  void finish(bool ready, const QString& message);
  qint64 lap();

  DemoFiles files_;
  Document* document_;
  AsyncClipLoader* loader_;
  WorkflowController* workflow_;
  QElapsedTimer clock_;
  qint64 lastLap_ = 0;
  Timings timings_;
  QString message_;
  bool done_ = false;
  bool ready_ = false;
};

}  // namespace chaoreo
