#include "ui/export/video_export_task.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>

namespace chaoreo {
namespace {

// Drawing a 1280×720 frame takes 10–40 ms under llvmpipe: batches this long keep the window
// answering within a frame or two of a click.
constexpr int kBatchMilliseconds = 40;

}  // namespace

VideoExportTask::VideoExportTask(QWidget* dialogParent, VideoExportRequest request)
    : dialogParent_(dialogParent), request_(std::move(request)) {
  timer_.setInterval(0);
  connect(&timer_, &QTimer::timeout, this, &VideoExportTask::renderSome);
}

VideoExportTask::~VideoExportTask() {
  run_.reset();
  delete dialog_;
}

void VideoExportTask::start() {
  PlayblastJob job;
  for (std::size_t c = 0; c < request_.clips.size(); ++c) {
    const LoadedClip& loaded = request_.clips[c];
    sceneClips_.push_back({loaded.clip.get(), &loaded.extent});
    if (c < request_.colors.size()) sceneClips_.back().color = request_.colors[c];
  }
  if (!sceneClips_.empty()) {
    // The active clip's trail covers the exported frames, as the viewer's covers the play range.
    sceneClips_.front().trailBegin = request_.choice.range.in;
    sceneClips_.front().trailEnd = request_.choice.range.out;
  }
  job.clips = sceneClips_;
  job.firstFrame = request_.choice.range.in;
  job.lastFrame = request_.choice.range.out;
  job.frameTime = request_.frameTime;
  job.look = request_.look;
  job.camera = request_.camera;
  job.frameFirst = request_.choice.frameDancers;
  job.followDancer = request_.choice.followDancer;
  job.video.width = request_.choice.size.width();
  job.video.height = request_.choice.size.height();
  job.video.fps = request_.choice.framesPerSecond;
  job.video.crf = request_.choice.quality;
  job.video.audioFile = request_.soundFile.toStdString();
  job.video.audioStartSeconds = request_.soundStartSeconds;
  job.output = request_.path.toStdString();
  running_ = true;
  try {
    run_ = std::make_unique<PlayblastRun>(job);
  } catch (const std::exception& error) {
    // Reported from the event loop, like every other ending, so callers connect first.
    const QString message = QString::fromStdString(error.what());
    QTimer::singleShot(0, this, [this, message] { end({false, message, {}}); });
    return;
  }
  if (dialogParent_) {
    dialog_ = new QProgressDialog(tr("Rendering %1…").arg(QFileInfo(request_.path).fileName()),
                                  tr("Cancel"), 0, run_->frameCount(), dialogParent_);
    dialog_->setWindowTitle(tr("Export Video"));
    dialog_->setWindowModality(Qt::WindowModal);
    dialog_->setMinimumDuration(300);
    dialog_->setAutoClose(false);
    dialog_->setAutoReset(false);
    connect(dialog_, &QProgressDialog::canceled, this, &VideoExportTask::cancel);
  }
  timer_.start();
}

int VideoExportTask::framesRendered() const {
  return run_ ? run_->framesRendered() : 0;
}

void VideoExportTask::renderSome() {
  if (!run_) return;
  QElapsedTimer clock;
  clock.start();
  try {
    bool more = true;
    while (clock.elapsed() < kBatchMilliseconds && (more = run_->step())) {
    }
    emit progressed(run_->framesRendered(), run_->frameCount());
    if (dialog_) dialog_->setValue(run_->framesRendered());
    if (more) return;
    timer_.stop();
    if (dialog_) dialog_->setLabelText(tr("Finishing the file…"));
    run_->finish();
    const VideoExportChoice& c = request_.choice;
    end({false,
         {},
         tr("Exported %1 video frames (%2 × %3 at %4 fps) to %5")
             .arg(run_->frameCount())
             .arg(c.size.width())
             .arg(c.size.height())
             .arg(c.framesPerSecond, 0, 'g', 5)
             .arg(QFileInfo(request_.path).fileName())});
  } catch (const std::exception& error) {
    end({false, QString::fromStdString(error.what()), {}});
  }
}

void VideoExportTask::cancel() {
  if (!running_) return;
  end({true, {}, {}});
}

void VideoExportTask::end(ExportOutcome outcome) {
  if (!running_) return;
  running_ = false;
  timer_.stop();
  run_.reset();  // unfinished: the encoder stops and the temporary file is removed
  if (dialog_) dialog_->hide();
  emit finished(outcome);
}

void VideoExportTask::waitUntilDone() {
  while (running_)
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
}

VideoExportTask* startVideoExport(QWidget* parent, VideoExportRequest request,
                                  std::function<void(const ExportOutcome&)> done) {
  auto* task = new VideoExportTask(parent, std::move(request));
  QObject::connect(task, &VideoExportTask::finished, task,
                   [task, done](const ExportOutcome& outcome) {
                     if (done) done(outcome);
                     task->deleteLater();
                   });
  task->start();
  return task;
}

}  // namespace chaoreo
