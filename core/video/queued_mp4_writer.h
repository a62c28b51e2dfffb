#pragma once
// An Mp4Writer on its own thread: the caller hands over frames (pixels read back from
// OpenGL) and goes on drawing the next while the previous ones are converted and encoded.
// Rendering and encoding overlap, so a video costs about the slower of the two, not the sum.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "core/video/mp4_writer.h"

namespace chaoreo {

struct OwnedRgbaFrame {
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes
  bool bottomUp = false;             // rows stored last row first, as glReadPixels gives them
};

class QueuedMp4Writer {
 public:
  // Opens the file and the encoder at once (throws FileError as Mp4Writer does).
  // At most `capacity` frames wait; write() blocks while the queue is full.
  QueuedMp4Writer(const std::filesystem::path& out, const VideoSettings& settings,
                  int capacity = 4);
  // Without finish(): stops the worker and discards the file (the cancelled export).
  ~QueuedMp4Writer();
  QueuedMp4Writer(const QueuedMp4Writer&) = delete;
  QueuedMp4Writer& operator=(const QueuedMp4Writer&) = delete;

  // Queues a frame. Rethrows the encoder's error if it failed on an earlier frame.
  void write(OwnedRgbaFrame frame);
  // A buffer to fill for the next frame, reused from encoded ones (saves page faults).
  std::vector<std::uint8_t> takeBuffer();
  int framesEncoded() const;

  // Waits for the queued frames, finishes the file and renames it into place; rethrows.
  void finish();

 private:
  void run();

  VideoSettings settings_;
  Mp4Writer writer_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<OwnedRgbaFrame> queue_;
  std::vector<std::vector<std::uint8_t>> spare_;
  std::exception_ptr error_;
  int encoded_ = 0;
  bool closing_ = false;  // no more frames come
  bool stop_ = false;     // drop what is queued
  std::thread worker_;
};

}  // namespace chaoreo
