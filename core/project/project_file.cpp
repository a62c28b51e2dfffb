#include "core/project/project_file.h"

#include <fmt/format.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "core/io/atomic_file_set.h"
#include "core/io/file_error.h"
#include "core/io/json_document.h"
#include "core/io/output_lock.h"
#include "core/io/text_file.h"

namespace chaoreo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Markers on one clip (docs/limits.md), checked before any is read.
constexpr std::size_t kMaxClipMarkers = 100'000;

// A problem inside the document; becomes FileError(file, 0, what()) at the boundary.
class FormatProblem : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- writing -------------------------------------------------------------------------------

json pathToJson(const fs::path& path, const fs::path& baseDir) {
  json out = json::object();
  const fs::path absolute = path.empty() ? path : fs::absolute(path).lexically_normal();
  out["absolute"] = absolute.generic_string();
  std::string relative;
  if (!absolute.empty() && !baseDir.empty()) {
    relative =
        absolute.lexically_relative(fs::absolute(baseDir).lexically_normal()).generic_string();
  }
  out["relative"] = relative;
  return out;
}

json vectorToJson(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

const char* editKindName(VocabularyEdit::Kind kind) {
  switch (kind) {
    case VocabularyEdit::Kind::Rename:
      return "rename";
    case VocabularyEdit::Kind::Delete:
      return "delete";
    case VocabularyEdit::Kind::Merge:
      return "merge";
  }
  return "rename";
}

json parametersToJson(const VariationParameters& p) {
  return {{"system", p.system},
          {"systemParameters", p.systemParameters},
          {"initialCondition", vectorToJson(p.initialCondition)},
          {"perturbation", vectorToJson(p.perturbation)},
          {"step", p.step},
          {"transientSteps", p.transientSteps},
          {"stride", p.stride},
          {"mapping", p.mapping},
          {"projection", p.projection},
          {"length", p.length ? json(*p.length) : json(nullptr)},
          {"rotationWeight", p.rotationWeight},
          {"jarringThreshold", p.jarringThreshold},
          {"placement", p.placement}};
}

json fillToJson(const ProjectFill& fill) {
  json rotations = json::array();
  json translations = json::array();
  for (std::size_t f = 0; f < fill.rotations.size(); ++f) {
    json r = json::array();
    for (const Eigen::Quaterniond& q : fill.rotations[f]) {
      r.insert(r.end(), {q.w(), q.x(), q.y(), q.z()});
    }
    json t = json::array();
    for (const Eigen::Vector3d& v : fill.translations[f]) t.insert(t.end(), {v.x(), v.y(), v.z()});
    rotations.push_back(std::move(r));
    translations.push_back(std::move(t));
  }
  return {{"transitionIndex", fill.transitionIndex},
          {"begin", fill.begin},
          {"end", fill.end},
          {"rotations", std::move(rotations)},
          {"translations", std::move(translations)},
          {"mode", fill.inserts() ? "insert" : "keep-length"},
          {"shift", vectorToJson(fill.shift)},
          {"search",
           {{"reachedGoal", fill.reachedGoal},
            {"cost", fill.cost},
            {"expansions", fill.expansions},
            {"milliseconds", fill.milliseconds},
            {"method", fill.method},
            {"observedSteps", fill.observedSteps},
            {"bridgedSteps", fill.bridgedSteps}}}};
}

json variationToJson(const ProjectVariation& v) {
  json transitions = json::array();
  for (const ProjectTransition& t : v.transitions) {
    transitions.push_back({{"index", t.index},
                           {"from", t.from},
                           {"to", t.to},
                           {"score", t.score},
                           {"jarring", t.jarring}});
  }
  json fills = json::array();
  for (const ProjectFill& f : v.fills) fills.push_back(fillToJson(f));
  return {{"name", v.name},
          {"sourceClip", v.sourceClip},
          {"parameters", parametersToJson(v.parameters)},
          {"order", v.order},
          {"transitions", std::move(transitions)},
          {"fills", std::move(fills)}};
}

// ---- reading -------------------------------------------------------------------------------

std::string child(const std::string& where, std::string_view key) {
  return where.empty() ? std::string(key) : where + "." + std::string(key);
}
std::string element(const std::string& where, std::size_t i) {
  return fmt::format("{}[{}]", where, i);
}

const json& member(const json& object, std::string_view key, const std::string& where) {
  if (!object.is_object()) throw FormatProblem(where + " is not an object");
  auto it = object.find(key);
  if (it == object.end()) throw FormatProblem(child(where, key) + " is missing");
  return *it;
}

const json& arrayMember(const json& object, std::string_view key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_array()) throw FormatProblem(child(where, key) + " is not an array");
  return v;
}

// An array of at most `limit` entries (docs/limits.md), checked before anything is built
// from it.
const json& arrayMemberAtMost(const json& object, std::string_view key, const std::string& where,
                              std::size_t limit) {
  const json& v = arrayMember(object, key, where);
  if (v.size() > limit) {
    throw FormatProblem(
        fmt::format("{} has {} entries, over the limit of {}", child(where, key), v.size(), limit));
  }
  return v;
}

long long asInteger(const json& v, const std::string& where) {
  if (!v.is_number_integer()) throw FormatProblem(where + " is not an integer");
  return v.get<long long>();
}

int asInt(const json& v, const std::string& where) {
  const long long value = asInteger(v, where);
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    throw FormatProblem(fmt::format("{} = {} is out of range", where, value));
  }
  return static_cast<int>(value);
}

double asDouble(const json& v, const std::string& where) {
  if (!v.is_number()) throw FormatProblem(where + " is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw FormatProblem(where + " is not finite");
  return d;
}

int intMember(const json& o, std::string_view key, const std::string& where) {
  return asInt(member(o, key, where), child(where, key));
}
double doubleMember(const json& o, std::string_view key, const std::string& where) {
  return asDouble(member(o, key, where), child(where, key));
}
bool boolMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = member(o, key, where);
  if (!v.is_boolean()) throw FormatProblem(child(where, key) + " is not true or false");
  return v.get<bool>();
}
std::string stringMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = member(o, key, where);
  if (!v.is_string()) throw FormatProblem(child(where, key) + " is not a string");
  return v.get<std::string>();
}

Eigen::Vector3d vectorMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = arrayMember(o, key, where);
  const std::string at = child(where, key);
  if (v.size() != 3) throw FormatProblem(at + " does not have 3 numbers");
  return {asDouble(v[0], element(at, 0)), asDouble(v[1], element(at, 1)),
          asDouble(v[2], element(at, 2))};
}

std::vector<int> intArrayMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = arrayMember(o, key, where);
  const std::string at = child(where, key);
  std::vector<int> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(asInt(v[i], element(at, i)));
  return out;
}

// Relative (against baseDir) if that file exists, else absolute; a missing file keeps the
// absolute path so the editor can say where the clip used to be.
fs::path pathMember(const json& o, std::string_view key, const std::string& where,
                    const fs::path& baseDir) {
  const json& p = member(o, key, where);
  const std::string at = child(where, key);
  const std::string absolute = stringMember(p, "absolute", at);
  const std::string relative = stringMember(p, "relative", at);
  std::error_code ec;
  if (!relative.empty() && !baseDir.empty()) {
    const fs::path candidate = (fs::absolute(baseDir) / relative).lexically_normal();
    if (fs::exists(candidate, ec)) return candidate;
  }
  if (!absolute.empty()) return fs::path(absolute);
  if (!relative.empty() && !baseDir.empty())
    return (fs::absolute(baseDir) / relative).lexically_normal();
  return {};
}

VariationParameters parametersFromJson(const json& o, const std::string& where) {
  VariationParameters p;
  p.system = stringMember(o, "system", where);
  const json& params = arrayMember(o, "systemParameters", where);
  if (params.size() != 3)
    throw FormatProblem(child(where, "systemParameters") + " needs 3 numbers");
  for (std::size_t i = 0; i < 3; ++i) {
    p.systemParameters[i] = asDouble(params[i], element(child(where, "systemParameters"), i));
  }
  p.initialCondition = vectorMember(o, "initialCondition", where);
  p.perturbation = vectorMember(o, "perturbation", where);
  p.step = doubleMember(o, "step", where);
  p.transientSteps = intMember(o, "transientSteps", where);
  p.stride = intMember(o, "stride", where);
  p.mapping = stringMember(o, "mapping", where);
  p.projection = stringMember(o, "projection", where);
  const json& length = member(o, "length", where);
  if (!length.is_null()) p.length = asInt(length, child(where, "length"));
  p.rotationWeight = doubleMember(o, "rotationWeight", where);
  p.jarringThreshold = doubleMember(o, "jarringThreshold", where);
  // Optional: projects written before travel placement existed played every root as captured.
  p.placement = o.contains("placement") ? stringMember(o, "placement", where) : "absolute";
  return p;
}

ProjectFill fillFromJson(const json& o, const std::string& where) {
  ProjectFill fill;
  fill.transitionIndex = intMember(o, "transitionIndex", where);
  fill.begin = intMember(o, "begin", where);
  fill.end = intMember(o, "end", where);
  const json& rotations = arrayMemberAtMost(o, "rotations", where, kMaxVariationFrames);
  const json& translations = arrayMemberAtMost(o, "translations", where, kMaxVariationFrames);
  if (rotations.size() != translations.size()) {
    throw FormatProblem(where + ": rotations and translations have different frame counts");
  }
  for (std::size_t f = 0; f < rotations.size(); ++f) {
    const std::string rAt = element(child(where, "rotations"), f);
    const std::string tAt = element(child(where, "translations"), f);
    const json& r = rotations[f];
    const json& t = translations[f];
    if (!r.is_array() || r.size() % 4 != 0)
      throw FormatProblem(rAt + " is not 4 numbers per joint");
    if (r.size() / 4 > kMaxFillJoints) {
      throw FormatProblem(
          fmt::format("{} has {} joints, over the limit of {}", rAt, r.size() / 4, kMaxFillJoints));
    }
    if (!t.is_array() || t.size() != r.size() / 4 * 3) {
      throw FormatProblem(tAt + " is not 3 numbers per joint");
    }
    std::vector<Eigen::Quaterniond> frameRotations;
    std::vector<Eigen::Vector3d> frameTranslations;
    for (std::size_t j = 0; j < r.size() / 4; ++j) {
      const Eigen::Quaterniond q(asDouble(r[4 * j], rAt), asDouble(r[4 * j + 1], rAt),
                                 asDouble(r[4 * j + 2], rAt), asDouble(r[4 * j + 3], rAt));
      if (std::abs(q.norm() - 1.0) > 1e-6) {
        throw FormatProblem(fmt::format("{}: joint {} is not a unit quaternion", rAt, j));
      }
      frameRotations.push_back(q);
      frameTranslations.emplace_back(asDouble(t[3 * j], tAt), asDouble(t[3 * j + 1], tAt),
                                     asDouble(t[3 * j + 2], tAt));
    }
    fill.rotations.push_back(std::move(frameRotations));
    fill.translations.push_back(std::move(frameTranslations));
  }
  const json& search = member(o, "search", where);
  const std::string searchAt = child(where, "search");
  fill.reachedGoal = boolMember(search, "reachedGoal", searchAt);
  fill.cost = doubleMember(search, "cost", searchAt);
  fill.expansions =
      asInteger(member(search, "expansions", searchAt), child(searchAt, "expansions"));
  fill.milliseconds = doubleMember(search, "milliseconds", searchAt);
  // Optional (projects written before one smoothing path existed lack them): "mode" is implied
  // by begin == end and only checked; the step counts read as 0, the method as "search".
  if (search.contains("method")) {
    fill.method = stringMember(search, "method", searchAt);
    if (fill.method != "exemplar" && fill.method != "search" && fill.method != "interpolation") {
      throw FormatProblem(child(searchAt, "method") +
                          " is not \"exemplar\", \"search\" or \"interpolation\"");
    }
  }
  if (search.contains("observedSteps"))
    fill.observedSteps = intMember(search, "observedSteps", searchAt);
  if (search.contains("bridgedSteps"))
    fill.bridgedSteps = intMember(search, "bridgedSteps", searchAt);
  if (o.contains("shift")) fill.shift = vectorMember(o, "shift", where);
  if (o.contains("mode")) {
    const std::string mode = stringMember(o, "mode", where);
    if (mode != (fill.inserts() ? "insert" : "keep-length")) {
      throw FormatProblem(fmt::format("{}: mode \"{}\" does not match frames [{}, {})",
                                      child(where, "mode"), mode, fill.begin, fill.end));
    }
  }
  return fill;
}

ProjectVariation variationFromJson(const json& o, const std::string& where) {
  ProjectVariation v;
  v.name = stringMember(o, "name", where);
  v.sourceClip = intMember(o, "sourceClip", where);
  v.parameters = parametersFromJson(member(o, "parameters", where), child(where, "parameters"));
  arrayMemberAtMost(o, "order", where, kMaxVariationFrames);
  v.order = intArrayMember(o, "order", where);
  const json& transitions = arrayMemberAtMost(o, "transitions", where, kMaxVariationFrames);
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    const std::string at = element(child(where, "transitions"), i);
    const json& t = transitions[i];
    v.transitions.push_back({intMember(t, "index", at), intMember(t, "from", at),
                             intMember(t, "to", at), doubleMember(t, "score", at),
                             boolMember(t, "jarring", at)});
  }
  const json& fills = arrayMember(o, "fills", where);
  for (std::size_t i = 0; i < fills.size(); ++i) {
    v.fills.push_back(fillFromJson(fills[i], element(child(where, "fills"), i)));
  }
  return v;
}

VocabularyEdit editFromJson(const json& o, const std::string& where) {
  VocabularyEdit edit;
  const std::string kind = stringMember(o, "kind", where);
  if (kind == "rename") {
    edit.kind = VocabularyEdit::Kind::Rename;
  } else if (kind == "delete") {
    edit.kind = VocabularyEdit::Kind::Delete;
  } else if (kind == "merge") {
    edit.kind = VocabularyEdit::Kind::Merge;
  } else {
    throw FormatProblem(fmt::format("{}.kind \"{}\" is not rename, delete or merge", where, kind));
  }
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
  if (auto dancer = o.find("dancer"); dancer != o.end() && !dancer->is_null()) {
    const std::string dancerAt = child(at, "dancer");
    clip.dancer.name = stringMember(*dancer, "name", dancerAt);
    clip.dancer.color = stringMember(*dancer, "color", dancerAt);
    if (auto problem = dancerProblem(clip.dancer))
      throw FormatProblem(fmt::format("{}: {}", dancerAt, *problem));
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
                     {"playRange", std::move(playRange)},
                     {"dancer", c.dancer == ProjectDancer{}
                                    ? json()
                                    : json{{"name", c.dancer.name}, {"color", c.dancer.color}}}});
  }
  json variations = json::array();
  for (const ProjectVariation& v : project.variations) variations.push_back(variationToJson(v));
  json edits = json::array();
  for (const VocabularyEdit& e : project.vocabularyEdits) {
    edits.push_back({{"kind", editKindName(e.kind)},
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

std::string formatProject(const Project& project, const fs::path& baseDir) {
  return projectToJson(project, baseDir).dump(1) + "\n";
}

Project parseProject(std::string_view text, const fs::path& baseDir, const std::string& fileName) {
  if (text.size() > kMaxProjectBytes) {
    throw FileError(fileName, 0,
                    fmt::format("{} bytes, over the limit of {}", text.size(), kMaxProjectBytes));
  }
  // Nesting is refused before parsing (the free-form "editor" object could otherwise hold
  // brackets nested so deep that writing the project back recurses off the stack).
  const json document = parseJsonDocument(text, fileName, projectJsonLimits(), "project");
  return projectFromJson(document, baseDir, fileName);
}

void saveProject(const fs::path& path, const Project& project) {
  std::string text;
  try {
    text = formatProject(project, path.parent_path());
  } catch (const std::invalid_argument& e) {
    throw FileError(path.string(), 0, std::string("not saved: ") + e.what());
  }
  writeFileAtomically(path, text);
  removeStaleSaveTemporaries(path);
}

void saveProjectWithModel(const fs::path& path, const Project& project,
                          std::string_view modelText) {
  if (modelText.empty()) return saveProject(path, project);
  std::string text;
  try {
    text = formatProject(project, path.parent_path());
  } catch (const std::invalid_argument& e) {
    throw FileError(path.string(), 0, std::string("not saved: ") + e.what());
  }
  const OutputLock lock(path);
  const PendingFile files[] = {{project.model.path, modelText}, {path, text}};
  writeFileSetAtomically(files);
  removeStaleSaveTemporaries(path);
  removeStaleSaveTemporaries(project.model.path);
}

Project loadProject(const fs::path& path) {
  const std::string text = readWholeFile(path, kMaxProjectBytes);
  return parseProject(text, fs::absolute(path).parent_path(), path.string());
}

int removeStaleSaveTemporaries(const fs::path& path) {
  std::error_code ec;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string prefix = path.filename().string() + ".tmp-";
  int removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    int pid = 0;
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size();
    const auto [ptr, err] = std::from_chars(first, last, pid);
    if (err != std::errc() || ptr != last || pid <= 0) continue;
    // kill(pid, 0) fails with ESRCH only when no such process exists.
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code removeError;
    if (fs::remove(it->path(), removeError)) ++removed;
  }
  return removed;
}

}  // namespace chaoreo
