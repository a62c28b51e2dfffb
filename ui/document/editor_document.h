#pragma once
// The editor's document: the open clips and their per-clip edits (training flags, markers,
// play range), which clip is shown (and which beside it), the current frame, and the undo
// stack. Widgets read it and listen to its signals; every user edit is a QUndoCommand from
// ui/commands/ that calls the setters below. Opening clips and moving the playhead are
// navigation, not edits, so they are not on the undo stack.

#include <QObject>
#include <QUndoStack>
#include <vector>

#include "ui/document/loaded_clip.h"
#include "ui/document/timeline_marker.h"

namespace chaoreo {

class EditorDocument : public QObject {
  Q_OBJECT

 public:
  explicit EditorDocument(QObject* parent = nullptr);

  QUndoStack* undoStack() { return &undoStack_; }

  // --- clips ---
  int clipCount() const { return static_cast<int>(entries_.size()); }
  // Requires 0 <= index < clipCount().
  const LoadedClip& clip(int index) const { return entries_.at(index).loaded; }
  // Appends; the first clip added becomes the active one. Returns its index.
  int addClip(LoadedClip clip);
  bool isTraining(int index) const { return entries_.at(index).training; }
  void setTraining(int index, bool training);
  // Appends a clip the editor made (the shown variation), not a capture file: never in the
  // training corpus and not saved as a project clip. Returns its index.
  int addDerivedClip(LoadedClip clip);
  bool isDerived(int index) const { return entries_.at(index).derived; }
  // Swaps the motion of clip `index` (a variation whose fills changed), keeping its edits.
  void replaceClip(int index, LoadedClip clip);
  // Closes everything (a new or opened project); the undo stack is cleared too.
  void clear();

  // The clip the viewer and timeline show; -1 while nothing is open.
  int activeClipIndex() const { return active_; }
  const LoadedClip* activeClip() const;
  // Out-of-range indices are ignored. Keeps the frame's time when switching clips.
  void setActiveClip(int index);
  // A second character drawn beside the active one (original and variation); -1 for none.
  int compareClipIndex() const { return compare_; }
  void setCompareClip(int index);

  // --- time, all of the active clip ---
  int frameCount() const;      // 0 while nothing is open
  double frameTime() const;    // seconds per frame (1/30 while nothing is open)
  int currentFrame() const { return frame_; }
  // Clamped into [0, frameCount()).
  void setCurrentFrame(int frame);
  FrameRange playRange() const;
  // Clamped into the clip; in <= out.
  void setPlayRange(FrameRange range);
  const std::vector<TimelineMarker>& markers() const;
  // Markers stay sorted by frame; returns the position the marker was inserted at.
  int insertMarker(TimelineMarker marker);
  void removeMarker(int position);

 signals:
  void clipAdded(int index);
  void clipChanged(int index);  // its training flag or its motion (replaceClip) changed
  void aboutToClear();          // clear() is about to close every clip
  void cleared();               // every clip closed
  void activeClipChanged(int index);
  void compareClipChanged(int index);
  void currentFrameChanged(int frame);
  void playRangeChanged(chaoreo::FrameRange range);
  void markersChanged();

 private:
  struct Entry {
    LoadedClip loaded;
    bool training = true;  // clips opened into the corpus train the grammar unless unmarked
    bool derived = false;
    FrameRange range;
    std::vector<TimelineMarker> markers;
  };
  Entry* activeEntry();
  const Entry* activeEntry() const;

  QUndoStack undoStack_;
  std::vector<Entry> entries_;
  int active_ = -1;
  int compare_ = -1;
  int frame_ = 0;
};

}  // namespace chaoreo
