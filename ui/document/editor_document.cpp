#include "ui/document/editor_document.h"

#include <algorithm>
#include <cmath>

namespace chaoreo {

EditorDocument::EditorDocument(QObject* parent) : QObject(parent) {}

int EditorDocument::addClip(LoadedClip clip) {
  Entry entry;
  const int frames = clip.clip ? clip.clip->motion.frameCount() : 0;
  entry.range = {0, std::max(frames - 1, 0)};
  entry.loaded = std::move(clip);
  entries_.push_back(std::move(entry));
  const int index = clipCount() - 1;
  emit clipAdded(index);
  if (active_ < 0) setActiveClip(index);
  return index;
}

int EditorDocument::addDerivedClip(LoadedClip clip) {
  const int index = addClip(std::move(clip));
  entries_[index].training = false;
  entries_[index].derived = true;
  emit clipChanged(index);
  return index;
}

void EditorDocument::replaceClip(int index, LoadedClip clip) {
  if (index < 0 || index >= clipCount()) return;
  Entry& entry = entries_[index];
  const int frames = clip.clip ? clip.clip->motion.frameCount() : 0;
  entry.loaded = std::move(clip);
  entry.range.in = std::clamp(entry.range.in, 0, std::max(frames - 1, 0));
  entry.range.out = std::clamp(entry.range.out, entry.range.in, std::max(frames - 1, 0));
  emit clipChanged(index);
  if (index == active_ || index == compare_) {
    if (index == active_) emit playRangeChanged(entry.range);
    const int frame = frame_;
    frame_ = -1;  // the posture at this frame changed: redraw
    setCurrentFrame(frame);
  }
}

void EditorDocument::clear() {
  emit aboutToClear();
  undoStack_.clear();
  entries_.clear();
  active_ = -1;
  compare_ = -1;
  frame_ = 0;
  emit cleared();
  emit compareClipChanged(-1);
  emit activeClipChanged(-1);
  emit playRangeChanged(FrameRange{});
  emit markersChanged();
  emit currentFrameChanged(0);
}

void EditorDocument::setTraining(int index, bool training) {
  if (index < 0 || index >= clipCount() || entries_[index].training == training) return;
  if (training && entries_[index].derived) return;
  entries_[index].training = training;
  emit clipChanged(index);
}

const LoadedClip* EditorDocument::activeClip() const {
  const Entry* entry = activeEntry();
  return entry ? &entry->loaded : nullptr;
}

EditorDocument::Entry* EditorDocument::activeEntry() {
  return active_ >= 0 ? &entries_[active_] : nullptr;
}
const EditorDocument::Entry* EditorDocument::activeEntry() const {
  return active_ >= 0 ? &entries_[active_] : nullptr;
}

void EditorDocument::setActiveClip(int index) {
  if (index < 0 || index >= clipCount() || index == active_) return;
  const double seconds = active_ >= 0 ? frame_ * frameTime() : 0.0;
  active_ = index;
  if (compare_ == index) {
    compare_ = -1;
    emit compareClipChanged(-1);
  }
  emit activeClipChanged(index);
  emit playRangeChanged(playRange());
  emit markersChanged();
  frame_ = -1;  // force the signal: the posture changed even when the number did not
  setCurrentFrame(static_cast<int>(std::lround(seconds / frameTime())));
}

void EditorDocument::setCompareClip(int index) {
  if (index >= clipCount() || index == active_) index = -1;
  if (index < -1) index = -1;
  if (index == compare_) return;
  compare_ = index;
  emit compareClipChanged(index);
}

int EditorDocument::frameCount() const {
  const LoadedClip* loaded = activeClip();
  return loaded ? loaded->clip->motion.frameCount() : 0;
}

double EditorDocument::frameTime() const {
  const LoadedClip* loaded = activeClip();
  const double t = loaded ? loaded->clip->motion.frameTime() : 0.0;
  return t > 0.0 ? t : 1.0 / 30.0;
}

void EditorDocument::setCurrentFrame(int frame) {
  frame = std::clamp(frame, 0, std::max(frameCount() - 1, 0));
  if (frame == frame_) return;
  frame_ = frame;
  emit currentFrameChanged(frame);
}

FrameRange EditorDocument::playRange() const {
  const Entry* entry = activeEntry();
  return entry ? entry->range : FrameRange{};
}

void EditorDocument::setPlayRange(FrameRange range) {
  Entry* entry = activeEntry();
  if (!entry) return;
  const int last = std::max(frameCount() - 1, 0);
  range.in = std::clamp(range.in, 0, last);
  range.out = std::clamp(range.out, range.in, last);
  if (range == entry->range) return;
  entry->range = range;
  emit playRangeChanged(range);
}

const std::vector<TimelineMarker>& EditorDocument::markers() const {
  static const std::vector<TimelineMarker> none;
  const Entry* entry = activeEntry();
  return entry ? entry->markers : none;
}

int EditorDocument::insertMarker(TimelineMarker marker) {
  Entry* entry = activeEntry();
  if (!entry) return -1;
  auto at = std::upper_bound(entry->markers.begin(), entry->markers.end(), marker.frame,
                             [](int frame, const TimelineMarker& m) { return frame < m.frame; });
  const int position = static_cast<int>(at - entry->markers.begin());
  entry->markers.insert(at, std::move(marker));
  emit markersChanged();
  return position;
}

void EditorDocument::removeMarker(int position) {
  Entry* entry = activeEntry();
  if (!entry || position < 0 || position >= static_cast<int>(entry->markers.size())) return;
  entry->markers.erase(entry->markers.begin() + position);
  emit markersChanged();
}

}  // namespace chaoreo
