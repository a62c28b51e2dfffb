#include "render/playblast.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/video/queued_mp4_writer.h"
#include "render/body_framing.h"
#include "render/offscreen_view.h"

namespace chaoreo {
namespace {

double secondsPerFrame(const PlayblastJob& job) {
  if (job.frameTime > 0.0) return job.frameTime;
  if (!job.clips.empty() && job.clips.front().clip) {
    const double t = job.clips.front().clip->motion.frameTime();
    if (t > 0.0) return t;
  }
  return 1.0 / 30.0;
}

int lastFrameOf(const PlayblastJob& job) {
  if (job.lastFrame >= 0) return job.lastFrame;
  return job.clips.empty() || !job.clips.front().clip
             ? 0
             : job.clips.front().clip->motion.frameCount() - 1;
}

}  // namespace

std::string PlayblastJob::validate() const {
  if (clips.empty() || !clips.front().clip || !clips.front().extent) return "no clip to render";
  for (const SceneClip& shown : clips) {
    if (!shown.clip || !shown.extent) return "a clip to show is missing";
  }
  const int frames = clips.front().clip->motion.frameCount();
  if (frames == 0) return "the clip has no frames";
  const int last = lastFrameOf(*this);
  if (firstFrame < 0 || last >= frames || firstFrame > last) {
    return fmt::format("range {}:{} is outside the clip's frames 0:{}", firstFrame, last,
                       frames - 1);
  }
  if (output.empty()) return "no output file";
  return video.validate();
}

int PlayblastJob::videoFrameCount() const {
  const double seconds = (lastFrameOf(*this) - firstFrame + 1) * secondsPerFrame(*this);
  return std::max(1, static_cast<int>(std::lround(seconds * video.fps)));
}

int PlayblastJob::clipFrameAt(int index) const {
  const double seconds = index / video.fps;
  const int frame =
      firstFrame + static_cast<int>(std::floor(seconds / secondsPerFrame(*this) + 1e-6));
  return std::clamp(frame, firstFrame, lastFrameOf(*this));
}

PlayblastRun::PlayblastRun(const PlayblastJob& job) : job_(job) {
  if (const std::string problem = job_.validate(); !problem.empty()) {
    throw std::runtime_error(problem);
  }
  count_ = job_.videoFrameCount();
  view_ = std::make_unique<OffscreenView>(QSize(job_.video.width, job_.video.height));
  // The first frame is framed as the viewer frames it, from the same angles and aspect.
  OrbitCamera framed = job_.camera;
  const RenderScene first =
      buildClipScene(job_.clips, job_.firstFrame, secondsPerFrame(job_), job_.look);
  if (job_.frameFirst) {
    frameBodies(framed, first,
                static_cast<float>(job_.video.width) / static_cast<float>(job_.video.height));
  }
  // Half a second either side: steady through a step's sway, still with the dancer.
  const int smoothing =
      job_.followDancer ? static_cast<int>(std::lround(0.5 / secondsPerFrame(job_))) : 0;
  std::vector<glm::vec3> path =
      job_.followDancer ? job_.clips.front().extent->rootPath : std::vector<glm::vec3>{};
  camera_.emplace(framed, std::move(path), job_.firstFrame, smoothing);
  writer_ = std::make_unique<QueuedMp4Writer>(job_.output, job_.video);
}

PlayblastRun::~PlayblastRun() {
  writer_.reset();  // stops the encoder thread before the view goes
}

bool PlayblastRun::step() {
  if (next_ >= count_) return false;
  const int frame = job_.clipFrameAt(next_);
  const RenderScene scene = buildClipScene(job_.clips, frame, secondsPerFrame(job_), job_.look);
  std::vector<std::uint8_t> pixels = writer_->takeBuffer();
  view_->render(scene, camera_->at(frame), pixels);
  writer_->write({std::move(pixels), true});
  ++next_;
  return true;
}

int PlayblastRun::framesEncoded() const {
  return writer_->framesEncoded();
}

QString PlayblastRun::rendererName() const {
  return view_->rendererName();
}

void PlayblastRun::finish() {
  writer_->finish();
}

int runPlayblast(const PlayblastJob& job, const Progress& progress) {
  PlayblastRun run(job);
  while (run.step()) {
    progress.check();
    progress.report(static_cast<double>(run.framesRendered()) / run.frameCount(), "rendering");
  }
  progress.report(1.0, "encoding");
  run.finish();
  return run.frameCount();
}

}  // namespace chaoreo
