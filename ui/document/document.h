#pragma once
// The editor's one document (Tiled's model): everything the user edits and saves — the open
// clips with their per-clip edits (training-corpus mark, markers, play range), the grammar
// model and where it is stored, the training and variation parameters, the variations made
// from clips with their accepted fills — plus the undo stack, the project's file name and the
// modified flag (the undo stack's clean state). Views and controllers read it and listen to
// its signals; every user edit is a QUndoCommand from ui/commands/ that calls the mutators
// below. What is not an edit — opening clips, moving the playhead, which clip or variation is
// shown, the selected transitions, fills being previewed — is navigation: set directly, never
// on the undo stack. ProjectSession loads and saves it; WorkflowController runs the long jobs
// and applies their results as commands on it.

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <memory>
#include <string>
#include <vector>

#include "core/grammar/grammar_model.h"
#include "core/grammar/training_job.h"
#include "core/project/project.h"
#include "core/variation/smoothing_choice.h"
#include "core/variation/variation_generation.h"
#include "ui/document/loaded_clip.h"
#include "ui/document/play_range.h"
#include "ui/document/sound_track.h"
#include "ui/document/timeline_marker.h"

namespace chaoreo {

// A variation as the document holds it: what was generated (with its trajectories for the
// attractor view) and the clip it plays as (order plus accepted fills).
struct DocumentVariation {
  GeneratedVariation data;
  std::shared_ptr<const Clip> played;
};

// Regenerates the trajectories of saved variations (they are not stored; the same parameters
// give the same ones bit for bit) and replays them on `clips` (by project clip index).
// Throws std::out_of_range if a variation's source clip is missing, or what generation throws.
std::vector<DocumentVariation> replayVariations(const std::vector<ProjectVariation>& variations,
                                                const std::vector<LoadedClip>& clips);

// A transition Smooth found no fill for (output frame), and why.
struct SmoothingFailure {
  int transitionIndex = 0;
  QString problem;
};

class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);

  QUndoStack* undoStack() { return &undoStack_; }

  // --- file ---
  // The project file ("" while untitled) and the name the title shows.
  QString fileName() const { return fileName_; }
  void setFileName(const QString& fileName);
  QString displayName() const;
  // Edits since the last save or open: the undo stack is not at its clean state.
  bool isModified() const { return !undoStack_.isClean(); }

  // Closes everything (a new or opened project): clips, model, variations; the undo stack is
  // cleared too. The parameters the next Train and Generate use stay as they were.
  void clear();

  // --- clips ---
  int clipCount() const { return static_cast<int>(entries_.size()); }
  // Requires 0 <= index < clipCount().
  const LoadedClip& clip(int index) const { return entries_.at(index).loaded; }
  // Appends; the first clip added becomes the active one. Returns its index.
  int addClip(LoadedClip clip);
  bool isTraining(int index) const { return entries_.at(index).training; }
  void setTraining(int index, bool training);
  // A clip's timeline edits whether it is shown or not (a project's save and open).
  PlayRange clipPlayRange(int index) const { return entries_.at(index).range; }
  const std::vector<TimelineMarker>& clipMarkers(int index) const {
    return entries_.at(index).markers;
  }
  // Replaces a clip's play range (clamped into the clip, in <= out) and markers (kept sorted by
  // frame); out-of-range indices are ignored. Not an edit: no undo command.
  void restoreClipTimeline(int index, PlayRange range, std::vector<TimelineMarker> markers);
  // Appends a clip the editor made (the shown variation), not a capture file: never in the
  // training corpus and not saved as a project clip. Returns its index.
  int addDerivedClip(LoadedClip clip);
  bool isDerived(int index) const { return entries_.at(index).derived; }
  // Swaps the motion of clip `index` (a variation whose fills changed), keeping its edits.
  void replaceClip(int index, LoadedClip clip);
  // The rate a capture clip plays at when its header is wrong: 0 for the header's rate, which
  // headerFramesPerSecond gives. Setting it (SetCaptureRateCommand) retimes the clip's motion,
  // so every clock, the ruler, playback and export follow, and so do the variations made from
  // it. Derived clips, bad indices and rates outside (0, kMaxCaptureFps] are ignored.
  double captureRateOverride(int index) const { return entries_.at(index).captureFps; }
  double headerFramesPerSecond(int index) const;
  void setCaptureRate(int index, double framesPerSecond);
  // Who dances a capture clip: the name and colour the viewer, its caption and a video give
  // her (SetDancerCommand). Empty fields are the defaults: the clip's name, her place's colour.
  // Derived clips (the shown variation) keep the defaults; setting theirs is ignored.
  const ProjectDancer& dancer(int index) const { return entries_.at(index).dancer; }
  void setDancer(int index, ProjectDancer dancer);
  // What the caption calls the dancer of clip `index`: her name, or the clip's.
  QString dancerName(int index) const;

  // A capture clip variations can be made from (not derived), or null.
  std::shared_ptr<const Clip> sourceClip(int index) const;

  // The clip the viewer and timeline show; -1 while nothing is open.
  int activeClipIndex() const { return active_; }
  const LoadedClip* activeClip() const;
  // Out-of-range indices are ignored. Keeps the frame's time when switching clips.
  void setActiveClip(int index);
  // A second character drawn beside the active one (original and variation); -1 for none.
  int compareClipIndex() const { return compare_; }
  void setCompareClip(int index);

  // --- time, all of the active clip ---
  int frameCount() const;    // 0 while nothing is open
  double frameTime() const;  // seconds per frame (1/30 while nothing is open)
  int currentFrame() const { return frame_; }
  // Clamped into [0, frameCount()).
  void setCurrentFrame(int frame);
  PlayRange playRange() const;
  // Clamped into the clip; in <= out.
  void setPlayRange(PlayRange range);
  const std::vector<TimelineMarker>& markers() const;
  // Markers stay sorted by frame; returns the position the marker was inserted at.
  int insertMarker(TimelineMarker marker);
  void removeMarker(int position);
  // Gives the marker at `position` a new name (its frame and place stay); a bad position is
  // ignored.
  void renameMarker(int position, QString label);

  // --- sound track (one per project; docs/music.md) ---
  // Null for a silent project.
  const SoundTrack* soundTrack() const { return soundTrack_ ? &*soundTrack_ : nullptr; }
  // Replaces the whole track (Open Sound Track and its undo; opening a project).
  void setSoundTrack(std::optional<SoundTrack> track);
  // Where the music sits against the dance: the sound time at frame 0, and the beat that is
  // count 1. Ignored without a track.
  void setSoundTrackTiming(double offsetSeconds, int oneBeat);
  // The decoded file's waveform arrived (navigation, not an edit): kept only if the track
  // still plays `path`.
  void setSoundTrackWaveform(const std::filesystem::path& path,
                             std::shared_ptr<const WaveformSummary> waveform);

  // --- grammar model and training ---
  const GrammarModel* model() const { return model_.get(); }
  std::shared_ptr<const GrammarModel> sharedModel() const { return model_; }
  void setModel(std::shared_ptr<const GrammarModel> model);
  // Where the model is stored ("" for a model trained and not saved yet).
  QString modelPath() const { return modelPath_; }
  void setModelPath(const QString& path) { modelPath_ = path; }
  // What the next Train uses.
  const TrainingOptions& trainingOptions() const { return trainingOptions_; }
  void setTrainingOptions(const TrainingOptions& options) { trainingOptions_ = options; }

  // --- variation parameters: what the next Generate uses (the Variation panel edits them) ---
  const VariationParameters& variationParameters() const { return parameters_; }
  void setVariationParameters(const VariationParameters& parameters);
  // --- smoothing choice: the fill length and mode the next Smooth uses (the track's controls
  // edit it, SetSmoothingChoiceCommand; saved in the project) ---
  const SmoothingChoice& smoothingChoice() const { return smoothing_; }
  void setSmoothingChoice(const SmoothingChoice& choice);

  // "variation N of <clip>", N counting every variation made in this editor.
  std::string nextVariationName(const std::string& clipName);

  // --- variations ---
  int variationCount() const { return static_cast<int>(variations_.size()); }
  const GeneratedVariation& variation(int index) const { return variations_.at(index).data; }
  // The variation as it plays (order plus accepted fills), rebuilt when fills change.
  std::shared_ptr<const Clip> playedVariation(int index) const;
  // Inserts at `index` (0..count) and makes it active.
  void insertVariation(int index, GeneratedVariation variation);
  void removeVariation(int index);
  int activeVariation() const { return activeVariation_; }
  void setActiveVariation(int index);  // -1 for none; out of range is ignored
  // Replaces every variation (a loaded project's, from replayVariations).
  void restoreVariations(std::vector<DocumentVariation> variations, int active,
                         std::vector<int> selection);
  std::vector<ProjectVariation> projectVariations() const;
  // The derived clip that shows the active variation, -1 before the first one is shown.
  int shownVariationClip() const;

  // Replaces a variation's order and its scored transitions (transitions moved onto beats),
  // keeping its length, fills and trajectories; the variation is replayed. Requires a valid
  // index and an order of the same length.
  void setVariationOrder(int variation, std::vector<int> order,
                         std::vector<ProjectTransition> transitions);

  // --- fills of one variation (positions into its sorted fill list) ---
  int insertFill(int variation, ProjectFill fill);  // returns the position
  ProjectFill removeFill(int variation, int position);
  // Many fills at once (an Accept of every preview): the variation is replayed once, not once
  // per fill, and variationChanged is emitted once. Returns the positions the fills hold after
  // the insertion, sorted; throws std::invalid_argument (changing nothing) if one overlaps
  // another or an accepted fill.
  std::vector<int> insertFills(int variation, std::vector<ProjectFill> fills);
  // Takes out the fills at `positions` (as insertFills returned them); returns them in
  // position order.
  std::vector<ProjectFill> removeFills(int variation, const std::vector<int>& positions);

  // --- selection of transitions of the active variation (output frames) ---
  const std::vector<int>& selectedTransitions() const { return selection_; }
  void setSelectedTransitions(std::vector<int> frames);
  // Selects every jarring transition of the active variation not already filled.
  void selectJarring();

  // --- previews: fills found by Smooth, not yet accepted (drawn hatched on the track) ---
  const std::vector<ProjectFill>& previews() const { return previews_; }
  void setPreviews(std::vector<ProjectFill> fills);
  // The last smoothing's transitions that found no fill, with why: one line each ("frame 812:
  // ..."), and the reason for one transition (its tooltip on the Variation track), "" if none.
  QStringList smoothingFailures() const;
  QString smoothingFailure(int transitionIndex) const;
  void setSmoothingFailures(std::vector<SmoothingFailure> failures);

 signals:
  void fileNameChanged();
  void modifiedChanged(bool modified);
  void clipAdded(int index);
  void clipChanged(int index);  // its training flag or its motion (replaceClip) changed
  void dancerChanged(int index);
  void aboutToClear();          // clear() is about to close every clip
  void cleared();               // every clip closed
  void activeClipChanged(int index);
  void compareClipChanged(int index);
  void currentFrameChanged(int frame);
  void playRangeChanged(chaoreo::PlayRange range);
  void markersChanged();
  void modelChanged();
  void variationParametersChanged();
  void smoothingChoiceChanged();
  void variationsChanged();          // inserted or removed
  void variationChanged(int index);  // its fills or its order changed
  void activeVariationChanged(int index);
  void selectionChanged();
  void previewChanged();
  void soundTrackChanged();  // added, removed, moved, or its waveform arrived

 private:
  struct Entry {
    LoadedClip loaded;
    bool training = true;  // clips opened into the corpus train the grammar unless unmarked
    bool derived = false;
    PlayRange range;
    std::vector<TimelineMarker> markers;
    double headerFrameTime = 0.0;  // as the file said
    double captureFps = 0.0;       // 0: the header's
    ProjectDancer dancer;
  };
  Entry* activeEntry();
  const Entry* activeEntry() const;
  void replay(DocumentVariation& variation) const;

  QUndoStack undoStack_;
  QString fileName_;
  // Clips.
  std::vector<Entry> entries_;
  int active_ = -1;
  int compare_ = -1;
  int frame_ = 0;
  std::optional<SoundTrack> soundTrack_;
  // Grammar and parameters.
  std::shared_ptr<const GrammarModel> model_;
  QString modelPath_;
  TrainingOptions trainingOptions_;
  VariationParameters parameters_;
  SmoothingChoice smoothing_;
  int variationsMade_ = 0;
  // Variations.
  std::vector<DocumentVariation> variations_;
  int activeVariation_ = -1;
  std::vector<int> selection_;
  std::vector<ProjectFill> previews_;
  std::vector<SmoothingFailure> smoothingFailures_;
};

}  // namespace chaoreo
