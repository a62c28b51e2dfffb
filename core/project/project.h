#pragma once
// A Chaoreo project: the whole editing session a dancer saves and reopens — which clips are
// open (and which form the training corpus), which grammar model is used, the variations made
// from a clip (their parameters, order and transitions), the accepted smoothing fills, the
// vocabulary edits and the view state. Plain editable data; project_file.h reads and writes
// it as versioned JSON (docs/project-format.md).
//
// The project keeps its own copy of the variation parameters (plain numbers and names, not
// core/chaos types) so that the file format does not change whenever the chaos module grows;
// ui/workflow converts them to VariationSettings.

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/project/dancer.h"
namespace chaoreo {

// A named frame of a clip's timeline ("turn", "dip").
struct ProjectMarker {
  int frame = 0;
  std::string name;

  bool operator==(const ProjectMarker&) const = default;
};

// Inclusive frame range [in, out] of a clip, as the editor's in/out points set it.
struct ProjectPlayRange {
  int in = 0;
  int out = 0;

  bool operator==(const ProjectPlayRange&) const = default;
};

// The highest capture rate a clip may be given (motion capture runs at up to a few hundred).
inline constexpr double kMaxCaptureFps = 1000.0;

// A clip the project refers to (never embedded: clips are the dancer's own capture files).
struct ProjectClip {
  std::string name;
  std::filesystem::path path;  // absolute once loaded (resolved against the project folder)
  bool inCorpus = false;       // part of the training corpus
  // What the clip held when it was added: lets the editor check a relocated file is the same.
  int frameCount = 0;
  int jointCount = 0;
  // The rate the take was captured at when its header is wrong (the CMU salsa headers say 120
  // for a 60 fps capture); 0 plays it at the header's rate. Every clock, the ruler, playback
  // and export use it.
  double captureFps = 0.0;
  // The dancer's timeline edits of this clip (docs/project-format.md): named frames, and the
  // inclusive [in, out] range playback loops over; none plays the whole clip.
  std::vector<ProjectMarker> markers;  // sorted by frame
  std::optional<ProjectPlayRange> playRange;
  ProjectDancer dancer = {};  // who dances it: name and colour on screen (none: the defaults)
};

// The grammar model the project uses. `ownedByProject` means the editor trained (or edited)
// it and writes it beside the project file on save; otherwise it is the user's own file.
struct ProjectModel {
  std::filesystem::path path;  // empty: no model yet
  bool ownedByProject = false;
};

// The options of the last training run (what the training dialog shows again).
struct TrainingParameters {
  double errorBoundDeg = 5.0;
  int maxStates = 400;
  unsigned seed = 1;
  std::vector<std::string> maskedJoints;
};

// A variation's settings as plain values (names as in chaoreo-cli vary). The defaults are
// VariationSettings' own (core/variation/variation.h), so the editor, the project file and the CLI
// start from one set; tests/core/variation/variation_generation_test.cpp holds them equal.
struct VariationParameters {
  std::string system = "rossler";  // "rossler" | "lorenz"
  std::array<double, 3> systemParameters = {0.398, 2.0, 4.0};
  Eigen::Vector3d initialCondition = Eigen::Vector3d(1.0, 1.0, 1.0);
  Eigen::Vector3d perturbation = Eigen::Vector3d(0.05, 0.0, 0.0);  // enough to reshuffle a dance
  double step = 0.01;
  int transientSteps = 5000;
  int stride = 10;
  std::string mapping = "nearest3d";  // "nearest3d" | "nearest2d" | "dabby"
  std::string projection = "xy";      // "xy" | "xz" | "yz"
  std::optional<int> length;          // nullopt: the source's frame count
  double rotationWeight = 0.1;
  double jarringThreshold = 0.1;  // as chaoreo-cli vary: several frame steps (docs/chaos.md)
  // "travel" (each run continues from where the previous ended) | "absolute" (as captured).
  // A project written before the field existed reads as "absolute", as it was played then.
  std::string placement = "travel";

  bool operator==(const VariationParameters&) const = default;
};

// One abrupt transition of a variation as it was scored when generated.
struct ProjectTransition {
  int index = 0;  // output frame starting the new run
  int from = 0;   // source frame before
  int to = 0;     // source frame after
  double score = 0.0;
  bool jarring = false;

  bool operator==(const ProjectTransition&) const = default;
};

// An accepted smoothing: output frames [begin, end) of the variation are played as `frames`
// instead (the count may differ from end - begin). Postures are stored in full so that the
// project reopens exactly as it was even if the model is retrained. A keep-length fill
// replaces as many frames as it has; an insert fill has begin == end (transition_smoothing.h).
struct ProjectFill {
  int transitionIndex = 0;  // the transition (output frame) it smooths
  int begin = 0;
  int end = 0;
  std::vector<std::vector<Eigen::Quaterniond>> rotations;  // [frame][joint]
  std::vector<std::vector<Eigen::Vector3d>> translations;  // [frame][joint]
  // What the search reported (shown in the inspector).
  bool reachedGoal = false;
  double cost = 0.0;
  long long expansions = 0;
  double milliseconds = 0.0;
  // How the frames were made: "search" (the grammar's path) or "interpolation" (no path).
  std::string method = "search";
  int observedSteps = 0;  // path steps where every joint's move was observed in the corpus
  int bridgedSteps = 0;   // path steps where some joint took a kinematic bridge
  // Added to the root translation of every later frame of the variation: an insert fill under
  // travel placement moves what follows along the floor so the dancer keeps its pace.
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();

  bool inserts() const { return begin == end; }
  int frameCount() const { return static_cast<int>(rotations.size()); }
};

struct ProjectVariation {
  std::string name;
  int sourceClip = 0;  // index into Project::clips
  VariationParameters parameters;
  std::vector<int> order;  // source frame played at each output frame
  std::vector<ProjectTransition> transitions;
  std::vector<ProjectFill> fills;  // sorted by begin, never overlapping
};

// A change the dancer made to the model's vocabulary, in the order made; re-applied to the
// model file when it is not owned by the project.
struct VocabularyEdit {
  enum class Kind { Rename, Delete, Merge };
  Kind kind = Kind::Rename;
  std::string joint;
  std::vector<int> states;  // Rename/Delete: one state; Merge: the states merged into states[0]
  std::string label;        // Rename only

  bool operator==(const VocabularyEdit&) const = default;
};

struct ViewState {
  int currentFrame = 0;
  int activeClip = -1;                   // -1: none
  int activeVariation = -1;              // -1: none
  std::vector<int> selectedTransitions;  // output frames of the active variation
  std::string graphJoint;                // joint shown in the transition graph view
  std::string attractorProjection = "xy";
  // Anything else the editor wants back (camera, dock layout...): an object kept verbatim.
  nlohmann::json editor = nlohmann::json::object();
};

// The music the dance is made to (docs/music.md): referenced like a clip, never embedded. The
// beats are stored too, so nothing is lost when the sound file goes missing: the project opens,
// the counts stay, and the editor asks where the file went.
struct ProjectSoundTrack {
  std::filesystem::path path;  // absolute once loaded (resolved like clips)
  double offsetSeconds = 0.0;  // the time in the sound that plays at frame 0
  int oneBeat = 0;             // index of the beat that is count 1
  std::vector<double> beats;   // sound time of each beat, increasing (found, or from a tempo)
  double tempoBpm = 0.0;       // as found, tapped or typed; 0 unknown
  std::string beatSource = "detected";  // "detected" | "tapped" | "typed"
  double durationSeconds = 0.0;         // when added: lets the editor check a relocated file

  bool operator==(const ProjectSoundTrack&) const = default;
};

struct Project {
  std::vector<ProjectClip> clips;
  std::optional<ProjectSoundTrack> soundTrack;  // none: a silent project
  ProjectModel model;
  TrainingParameters training;
  std::vector<ProjectVariation> variations;
  std::vector<VocabularyEdit> vocabularyEdits;
  ViewState view;

  // A sentence naming the first inconsistency (a variation's source clip out of range, a fill
  // past the end of its variation, overlapping fills, ragged posture arrays...), or nullopt.
  std::optional<std::string> validate() const;
};

}  // namespace chaoreo
