#include "core/project/project_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/io/file_error.h"
#include "core/project/json_fields.h"
#include "core/project/project_variation_json.h"
#include "core/util/enum_names.h"

namespace chaoreo {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace json_fields;

namespace {

// Markers on one clip (docs/limits.md), checked before any is read.
constexpr std::size_t kMaxClipMarkers = 100'000;

// Written with the fallback "rename": the table lists every kind, so only a value made by a
// cast falls back, and then to a name that reads back.
constexpr EnumName<VocabularyEdit::Kind> kEditKindNames[] = {
    {VocabularyEdit::Kind::Rename, "rename"},
    {VocabularyEdit::Kind::Delete, "delete"},
    {VocabularyEdit::Kind::Merge, "merge"}};

VocabularyEdit editFromJson(const json& o, const std::string& where) {
  VocabularyEdit edit;
  const std::string kind = stringMember(o, "kind", where);
  const std::optional<VocabularyEdit::Kind> named = enumFromName(kEditKindNames, kind);
  if (!named) {
    throw FormatProblem(fmt::format("{}.kind \"{}\" is not rename, delete or merge", where, kind));
  }
  edit.kind = *named;
  edit.joint = stringMember(o, "joint", where);
  edit.states = intArrayMember(o, "states", where);
  edit.label = stringMember(o, "label", where);
  return edit;
}

ViewState viewFromJson(const json& o, const std::string& where) {
  ViewState view;
  view.currentFrame = intMember(o, "currentFrame", where);
  view.activeClip = intMember(o, "activeClip", where);
  view.activeVariation = intMember(o, "activeVariation", where);
  view.selectedTransitions = intArrayMember(o, "selectedTransitions", where);
  view.graphJoint = stringMember(o, "graphJoint", where);
  view.attractorProjection = stringMember(o, "attractorProjection", where);
  view.editor = member(o, "editor", where);
  if (!view.editor.is_object()) throw FormatProblem(child(where, "editor") + " is not an object");
  return view;
}

// The sound track (docs/project-format.md), optional in the file: projects from before it
// load silent.
json soundTrackToJson(const ProjectSoundTrack& t, const fs::path& baseDir) {
  return {{"path", pathToJson(t.path, baseDir)},
          {"offsetSeconds", t.offsetSeconds},
          {"oneBeat", t.oneBeat},
          {"beats", t.beats},
          {"tempoBpm", t.tempoBpm},
          {"beatSource", t.beatSource},
          {"durationSeconds", t.durationSeconds}};
}

ProjectSoundTrack soundTrackFromJson(const json& o, const fs::path& baseDir) {
  const std::string at = "soundTrack";
  ProjectSoundTrack t;
  t.path = pathMember(o, "path", at, baseDir);
  t.offsetSeconds = doubleMember(o, "offsetSeconds", at);
  t.oneBeat = intMember(o, "oneBeat", at);
  const json& beats = arrayMemberAtMost(o, "beats", at, kMaxSoundTrackBeats);
  t.beats.reserve(beats.size());
  for (std::size_t i = 0; i < beats.size(); ++i)
    t.beats.push_back(asDouble(beats[i], element(child(at, "beats"), i)));
  t.tempoBpm = doubleMember(o, "tempoBpm", at);
  t.beatSource = stringMember(o, "beatSource", at);
  t.durationSeconds = doubleMember(o, "durationSeconds", at);
  return t;
}

// A clip's markers and play range: added after the first release, so a clip without them
// (an older project) has none. A play range outside the clip is Project::validate's to name.
void readClipTimeline(const json& o, const std::string& at, ProjectClip& clip) {
  if (auto markers = o.find("markers"); markers != o.end() && !markers->is_null()) {
    const json& list = arrayMemberAtMost(o, "markers", at, kMaxClipMarkers);
    const std::string listAt = child(at, "markers");
    for (std::size_t m = 0; m < list.size(); ++m) {
      const std::string markerAt = element(listAt, m);
      ProjectMarker marker;
      marker.frame = intMember(list[m], "frame", markerAt);
      // Checked here, before sorting, so that the error names the entry as the file has it.
      if (marker.frame < 0 || marker.frame >= clip.frameCount) {
        throw FormatProblem(fmt::format("{}.frame = {} is not one of the clip's {} frames",
                                        markerAt, marker.frame, clip.frameCount));
      }
      marker.name = stringMember(list[m], "name", markerAt);
      clip.markers.push_back(std::move(marker));
    }
    std::stable_sort(
        clip.markers.begin(), clip.markers.end(),
        [](const ProjectMarker& a, const ProjectMarker& b) { return a.frame < b.frame; });
  }
  if (auto fps = o.find("captureFps"); fps != o.end() && !fps->is_null()) {
    clip.captureFps = doubleMember(o, "captureFps", at);
    if (!(clip.captureFps > 0.0 && clip.captureFps <= kMaxCaptureFps)) {
      throw FormatProblem(fmt::format("{}.captureFps = {} is not a frame rate (0 < fps <= {})", at,
                                      clip.captureFps, kMaxCaptureFps));
    }
  }
  if (auto range = o.find("playRange"); range != o.end() && !range->is_null()) {
    const std::string rangeAt = child(at, "playRange");
    clip.playRange =
        ProjectPlayRange{intMember(*range, "in", rangeAt), intMember(*range, "out", rangeAt)};
  }
}

}  // namespace

json projectToJson(const Project& project, const fs::path& baseDir) {
  if (auto problem = project.validate())
    throw std::invalid_argument("invalid project: " + *problem);
  json clips = json::array();
  for (const ProjectClip& c : project.clips) {
    json markers = json::array();
    for (const ProjectMarker& m : c.markers)
      markers.push_back({{"frame", m.frame}, {"name", m.name}});
    json playRange =
        c.playRange ? json{{"in", c.playRange->in}, {"out", c.playRange->out}} : json();
    clips.push_back({{"name", c.name},
                     {"path", pathToJson(c.path, baseDir)},
                     {"inCorpus", c.inCorpus},
                     {"frameCount", c.frameCount},
                     {"jointCount", c.jointCount},
                     {"captureFps", c.captureFps > 0.0 ? json(c.captureFps) : json()},
                     {"markers", std::move(markers)},
                     {"playRange", std::move(playRange)}});
  }
  json variations = json::array();
  for (const ProjectVariation& v : project.variations) variations.push_back(variationToJson(v));
  json edits = json::array();
  for (const VocabularyEdit& e : project.vocabularyEdits) {
    edits.push_back({{"kind", enumName(kEditKindNames, e.kind, "rename")},
                     {"joint", e.joint},
                     {"states", e.states},
                     {"label", e.label}});
  }
  const ViewState& view = project.view;
  json soundTrack = project.soundTrack ? soundTrackToJson(*project.soundTrack, baseDir) : json();
  return {{"format", kProjectFormatName},
          {"version", kProjectFormatVersion},
          {"writtenBy", "Chaoreo " CHAOREO_VERSION},
          {"clips", std::move(clips)},
          {"soundTrack", std::move(soundTrack)},
          {"model",
           {{"path", pathToJson(project.model.path, baseDir)},
            {"ownedByProject", project.model.ownedByProject}}},
          {"training",
           {{"errorBoundDeg", project.training.errorBoundDeg},
            {"maxStates", project.training.maxStates},
            {"seed", project.training.seed},
            {"maskedJoints", project.training.maskedJoints}}},
          {"variations", std::move(variations)},
          {"vocabularyEdits", std::move(edits)},
          {"view",
           {{"currentFrame", view.currentFrame},
            {"activeClip", view.activeClip},
            {"activeVariation", view.activeVariation},
            {"selectedTransitions", view.selectedTransitions},
            {"graphJoint", view.graphJoint},
            {"attractorProjection", view.attractorProjection},
            {"editor", view.editor}}}};
}

Project projectFromJson(const json& document, const fs::path& baseDir,
                        const std::string& fileName) {
  try {
    if (!document.is_object()) throw FormatProblem("not a Chaoreo project (not a JSON object)");
    auto format = document.find("format");
    if (format == document.end() || !format->is_string() || *format != kProjectFormatName) {
      throw FormatProblem("not a Chaoreo project (no \"format\": \"chaoreo-project\")");
    }
    const int version = intMember(document, "version", "");
    if (version > kProjectFormatVersion) {
      throw FormatProblem(fmt::format(
          "written by a newer Chaoreo (project format version {}; this build reads up to {})",
          version, kProjectFormatVersion));
    }
    if (version < 1) throw FormatProblem(fmt::format("unknown project format version {}", version));

    Project project;
    const json& clips = arrayMemberAtMost(document, "clips", "", kMaxProjectClips);
    for (std::size_t i = 0; i < clips.size(); ++i) {
      const std::string at = element("clips", i);
      ProjectClip clip;
      clip.name = stringMember(clips[i], "name", at);
      clip.path = pathMember(clips[i], "path", at, baseDir);
      clip.inCorpus = boolMember(clips[i], "inCorpus", at);
      clip.frameCount = intMember(clips[i], "frameCount", at);
      clip.jointCount = intMember(clips[i], "jointCount", at);
      readClipTimeline(clips[i], at, clip);
      project.clips.push_back(std::move(clip));
    }
    const json& model = member(document, "model", "");
    project.model.path = pathMember(model, "path", "model", baseDir);
    project.model.ownedByProject = boolMember(model, "ownedByProject", "model");

    const json& training = member(document, "training", "");
    project.training.errorBoundDeg = doubleMember(training, "errorBoundDeg", "training");
    project.training.maxStates = intMember(training, "maxStates", "training");
    const long long seed = asInteger(member(training, "seed", "training"), "training.seed");
    if (seed < 0 || seed > std::numeric_limits<unsigned>::max()) {
      throw FormatProblem(fmt::format("training.seed = {} is out of range", seed));
    }
    project.training.seed = static_cast<unsigned>(seed);
    const json& masked = arrayMember(training, "maskedJoints", "training");
    for (std::size_t i = 0; i < masked.size(); ++i) {
      if (!masked[i].is_string()) {
        throw FormatProblem(element("training.maskedJoints", i) + " is not a string");
      }
      project.training.maskedJoints.push_back(masked[i].get<std::string>());
    }

    const json& variations = arrayMemberAtMost(document, "variations", "", kMaxProjectVariations);
    for (std::size_t i = 0; i < variations.size(); ++i) {
      project.variations.push_back(variationFromJson(variations[i], element("variations", i)));
    }
    const json& edits = arrayMemberAtMost(document, "vocabularyEdits", "", kMaxProjectEdits);
    for (std::size_t i = 0; i < edits.size(); ++i) {
      project.vocabularyEdits.push_back(editFromJson(edits[i], element("vocabularyEdits", i)));
    }
    project.view = viewFromJson(member(document, "view", ""), "view");
    if (auto track = document.find("soundTrack"); track != document.end() && !track->is_null())
      project.soundTrack = soundTrackFromJson(*track, baseDir);
    if (auto problem = project.validate()) throw FormatProblem(*problem);
    return project;
  } catch (const FormatProblem& problem) {
    throw FileError(fileName, 0, problem.what());
  }
}
}  // namespace chaoreo
