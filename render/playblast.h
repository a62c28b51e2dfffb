#pragma once
// A playblast: the 3D view of clips rendered offscreen frame by frame and encoded to an MP4
// (core/video). The CLI's `render-video` runs it in a loop; the editor's Export Video steps it
// from a timer on the GUI thread (the OpenGL thread) while the encoder works on its own
// thread, so the window keeps answering and Cancel works between frames.
//
// The camera is the viewer's: its angles (the editor's current ones, or the defaults),
// framed on the dancers at the first frame exactly as the viewer's "frame" (F) does, then
// sliding over the floor with the first dancer (render/body_framing.h).

#include <QString>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/util/progress.h"
#include "core/video/mp4_writer.h"
#include "render/body_framing.h"
#include "render/clip_scene.h"
#include "render/orbit_camera.h"

namespace chaoreo {

class OffscreenView;
class QueuedMp4Writer;

struct PlayblastJob {
  std::vector<SceneClip> clips;  // the first sets the frames; kept alive by the caller
  int firstFrame = 0;            // of the first clip, inclusive
  int lastFrame = -1;            // inclusive; -1: its last frame
  double frameTime = 0.0;        // seconds per frame of the first clip; 0: its header's
  SceneLook look;
  OrbitCamera camera;        // where to look from (its angles, at least)
  bool frameFirst = true;    // frame the dancers at the first frame (the viewer's F)
  bool followDancer = true;  // slide with the first dancer; false: the camera stays
  VideoSettings video;       // size, rate, quality, sound track
  std::filesystem::path output;

  // Empty when the job can run, else what is wrong with it.
  std::string validate() const;
  // Output frames: the range's duration (frames × frame time) at the video's rate.
  int videoFrameCount() const;
  // The first clip's frame shown in video frame `index`.
  int clipFrameAt(int index) const;
};

class PlayblastRun {
 public:
  // Creates the offscreen view and opens the file (throws std::runtime_error / FileError).
  explicit PlayblastRun(const PlayblastJob& job);
  ~PlayblastRun();  // before finish(): the partial file is discarded, OUT left as it was
  PlayblastRun(const PlayblastRun&) = delete;
  PlayblastRun& operator=(const PlayblastRun&) = delete;

  // Renders the next video frame and queues it for encoding; false when none are left.
  bool step();
  int framesRendered() const { return next_; }
  int frameCount() const { return count_; }
  int framesEncoded() const;
  QString rendererName() const;
  // Waits for the encoder and moves the finished file into place.
  void finish();

 private:
  PlayblastJob job_;
  int count_ = 0;
  int next_ = 0;
  std::unique_ptr<OffscreenView> view_;
  std::unique_ptr<QueuedMp4Writer> writer_;
  std::optional<FollowCamera> camera_;
};

// Runs the whole job, reporting progress ("rendering") and honouring cancellation
// (throws Cancelled; nothing is left on disk). Returns the frames written.
int runPlayblast(const PlayblastJob& job, const Progress& progress = {});

}  // namespace chaoreo
