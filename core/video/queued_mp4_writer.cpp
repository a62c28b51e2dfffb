#include "core/video/queued_mp4_writer.h"

#include <algorithm>

#include "core/io/file_error.h"

namespace chaoreo {

QueuedMp4Writer::QueuedMp4Writer(const std::filesystem::path& out, const VideoSettings& settings,
                                 int capacity)
    : settings_(settings),
      writer_(out, settings),
      capacity_(static_cast<std::size_t>(std::max(capacity, 1))),
      worker_([this] { run(); }) {}

QueuedMp4Writer::~QueuedMp4Writer() {
  {
    std::lock_guard lock(mutex_);
    stop_ = closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void QueuedMp4Writer::run() {
  for (;;) {
    OwnedRgbaFrame frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return stop_ || closing_ || !queue_.empty(); });
      if (stop_ || error_ || queue_.empty()) return;  // empty here means closing
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();  // room in the queue
    try {
      const std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(settings_.width) * 4;
      const std::uint8_t* top = frame.bottomUp
                                    ? frame.pixels.data() + (settings_.height - 1) * stride
                                    : frame.pixels.data();
      writer_.write({top, frame.bottomUp ? -stride : stride});
      std::lock_guard lock(mutex_);
      ++encoded_;
      if (spare_.size() < capacity_) spare_.push_back(std::move(frame.pixels));
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    changed_.notify_all();
  }
}

void QueuedMp4Writer::write(OwnedRgbaFrame frame) {
  const std::size_t expected = static_cast<std::size_t>(settings_.width) * settings_.height * 4;
  if (frame.pixels.size() != expected) {
    throw FileError(writer_.path().string(), 0, "a frame of the wrong size was given");
  }
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return error_ || queue_.size() < capacity_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(frame));
  lock.unlock();
  changed_.notify_all();
}

std::vector<std::uint8_t> QueuedMp4Writer::takeBuffer() {
  std::lock_guard lock(mutex_);
  if (spare_.empty())
    return std::vector<std::uint8_t>(static_cast<std::size_t>(settings_.width) * settings_.height *
                                     4);
  std::vector<std::uint8_t> buffer = std::move(spare_.back());
  spare_.pop_back();
  return buffer;
}

int QueuedMp4Writer::framesEncoded() const {
  std::lock_guard lock(mutex_);
  return encoded_;
}

void QueuedMp4Writer::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (error_) std::rethrow_exception(error_);
  writer_.finish();
}

}  // namespace chaoreo
