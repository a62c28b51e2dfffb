#include "core/grammar/model_file.h"

#include <fmt/format.h>

#include <charconv>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/grammar/kinematic_bridges.h"
#include "core/io/file_error.h"
#include "core/io/json_document.h"
#include "core/io/text_file.h"
#include "core/util/checksum.h"

namespace chaoreo {

namespace {

using nlohmann::json;

constexpr std::string_view kMagic = "CHAOREO-GRAMMAR";

json quaternionJson(const Eigen::Quaterniond& q) {
  return json::array({q.w(), q.x(), q.y(), q.z()});
}

json skeletonJson(const Skeleton& s) {
  json joints = json::array();
  for (const Joint& j : s.joints) {
    json channels = json::array();
    for (Channel c : j.channels) channels.push_back(channelName(c));
    joints.push_back({{"name", j.name},
                      {"parent", j.parent},
                      {"offset", {j.offset.x(), j.offset.y(), j.offset.z()}},
                      {"channels", channels}});
  }
  json sites = json::array();
  for (const EndSite& e : s.endSites) {
    sites.push_back({{"joint", e.joint}, {"offset", {e.offset.x(), e.offset.y(), e.offset.z()}}});
  }
  return {{"joints", joints},
          {"end_sites", sites},
          {"position_convention", positionConventionName(s.positionConvention)}};
}

json settingsJson(const TrainingSettings& s) {
  return {{"error_bound_deg", s.vocabulary.errorBoundDeg},
          {"coverage", s.vocabulary.coverage},
          {"max_states", s.vocabulary.maxStates},
          {"max_lloyd_iterations", s.vocabulary.maxLloydIterations},
          {"seed", s.vocabulary.seed},
          {"self_loops", selfLoopPolicyName(s.transitions.selfLoops)},
          {"self_loop_weight", s.transitions.selfLoopWeight},
          {"smoothing", s.transitions.smoothing},
          {"bridge_mass", s.transitions.bridgeMass},
          {"bridge_nearest", s.transitions.bridgeNearest},
          {"static_threshold_deg", s.staticThresholdDeg},
          {"source_files", s.sourceFiles}};
}

json payloadJson(const GrammarModel& model) {
  json joints = json::array();
  for (int j = 0; j < model.jointCount(); ++j) {
    json entry = {{"name", model.skeleton().joints[j].name}, {"modelled", model.isModelled(j)}};
    if (model.isModelled(j)) {
      const Vocabulary& v = model.vocabulary(j);
      json states = json::array();
      for (const Eigen::Quaterniond& q : v.states()) states.push_back(quaternionJson(q));
      json transitions = json::array();
      for (const Transition& t : model.graph(j).edges()) {
        if (t.count > 0) transitions.push_back({t.from, t.to, t.count});
      }
      json influence = json::array();
      if (model.influence().parentOf(j) >= 0) {
        for (const auto& e : model.influence().counts(j)) {
          influence.push_back({e.parentState, e.childState, e.count});
        }
      }
      const JointTrainingStats& st = model.stats(j);
      entry["states"] = states;
      if (v.hasLabels()) {
        json labels = json::array();
        for (int i = 0; i < v.size(); ++i) labels.push_back(v.label(i));
        entry["labels"] = labels;
      }
      entry["transitions"] = transitions;
      entry["influence"] = influence;
      entry["static"] = st.isStatic;
      entry["samples"] = st.samples;
      entry["error"] = {{"mean_deg", st.error.meanDeg},
                        {"p95_deg", st.error.p95Deg},
                        {"max_deg", st.error.maxDeg},
                        {"samples", st.error.samples}};
    }
    joints.push_back(entry);
  }
  return {{"skeleton", skeletonJson(model.skeleton())},
          {"settings", settingsJson(model.settings())},
          {"topology", model.influence().topology().parent},
          {"joints", joints}};
}

// Integers are read through these: nlohmann's get<int>() converts a float or an out-of-range
// integer unchecked (undefined behaviour), so a hostile file could smuggle values past the
// range checks.
std::int64_t integerIn(const json& j, std::int64_t lowest, std::int64_t highest,
                       std::string_view what) {
  if (!j.is_number_integer())
    throw std::invalid_argument(fmt::format("{} is not an integer", what));
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(highest)) {
    throw std::invalid_argument(fmt::format("{} is over {}", what, highest));
  }
  const auto value = j.get<std::int64_t>();
  if (value < lowest || value > highest) {
    throw std::invalid_argument(
        fmt::format("{} = {} is outside [{}, {}]", what, value, lowest, highest));
  }
  return value;
}

int intIn(const json& j, int lowest, int highest, std::string_view what) {
  return static_cast<int>(integerIn(j, lowest, highest, what));
}

int anyInt(const json& j, std::string_view what) {
  return intIn(j, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), what);
}

// An array of at most `limit` elements, checked before the caller allocates from its size.
const json& arrayAtMost(const json& j, std::size_t limit, std::string_view what) {
  if (!j.is_array()) throw std::invalid_argument(fmt::format("{} is not an array", what));
  if (j.size() > limit) {
    throw std::invalid_argument(
        fmt::format("{} has {} entries, over the limit of {}", what, j.size(), limit));
  }
  return j;
}

Eigen::Vector3d vector3(const json& j) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument("expected [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Skeleton skeletonFrom(const json& j) {
  Skeleton s;
  const json& joints = arrayAtMost(j.at("joints"), kMaxModelJoints, "skeleton joints");
  s.joints.reserve(joints.size());
  for (const json& jj : joints) {
    Joint joint;
    joint.name = jj.at("name").get<std::string>();
    joint.parent = anyInt(jj.at("parent"), "joint parent");
    if (joint.parent >= static_cast<int>(s.joints.size()) || joint.parent < -1 ||
        (joint.parent == -1) != s.joints.empty()) {
      throw std::invalid_argument(fmt::format("joint '{}' has a bad parent", joint.name));
    }
    joint.offset = vector3(jj.at("offset"));
    for (const json& c : arrayAtMost(jj.at("channels"), kMaxModelChannelsPerJoint, "channels")) {
      const auto channel = parseChannel(c.get<std::string>());
      if (!channel) throw std::invalid_argument(fmt::format("unknown channel in '{}'", joint.name));
      joint.channels.push_back(*channel);
    }
    s.joints.push_back(std::move(joint));
  }
  for (const json& e : arrayAtMost(j.at("end_sites"), kMaxModelJoints, "end sites")) {
    EndSite site{anyInt(e.at("joint"), "end site joint"), vector3(e.at("offset"))};
    if (site.joint < 0 || site.joint >= s.jointCount()) throw std::invalid_argument("bad end site");
    s.endSites.push_back(site);
  }
  const std::string convention = j.at("position_convention").get<std::string>();
  if (convention != "additive" && convention != "replace") {
    throw std::invalid_argument("bad position convention");
  }
  s.positionConvention =
      convention == "additive" ? PositionConvention::Additive : PositionConvention::Replace;
  if (s.joints.empty()) throw std::invalid_argument("skeleton has no joints");
  return s;
}

TrainingSettings settingsFrom(const json& j) {
  TrainingSettings s;
  s.vocabulary.errorBoundDeg = j.at("error_bound_deg").get<double>();
  s.vocabulary.coverage = j.at("coverage").get<double>();
  s.vocabulary.maxStates = anyInt(j.at("max_states"), "max_states");
  s.vocabulary.maxLloydIterations = anyInt(j.at("max_lloyd_iterations"), "max_lloyd_iterations");
  const json& seed = j.at("seed");
  if (!seed.is_number_unsigned()) throw std::invalid_argument("seed is not an unsigned integer");
  s.vocabulary.seed = seed.get<std::uint64_t>();
  const auto policy = parseSelfLoopPolicy(j.at("self_loops").get<std::string>());
  if (!policy) throw std::invalid_argument("unknown self-loop policy");
  s.transitions.selfLoops = *policy;
  s.transitions.selfLoopWeight = j.at("self_loop_weight").get<double>();
  s.transitions.smoothing = j.at("smoothing").get<double>();
  // Version 1 files predate the kinematic prior: they load with its defaults (the bridges are
  // derived from the stored vocabularies, the stored counts are the same evidence).
  if (j.contains("bridge_mass")) s.transitions.bridgeMass = j.at("bridge_mass").get<double>();
  if (j.contains("bridge_nearest")) {
    const json& nearest = j.at("bridge_nearest");
    if (!nearest.is_number_integer() || nearest.get<std::int64_t>() < 0 ||
        nearest.get<std::int64_t>() > 1000) {
      throw std::invalid_argument("bridge_nearest is not an integer in 0..1000");
    }
    s.transitions.bridgeNearest = nearest.get<int>();
  }
  s.staticThresholdDeg = j.at("static_threshold_deg").get<double>();
  s.sourceFiles = j.at("source_files").get<std::vector<std::string>>();
  return s;
}

GrammarModel modelFrom(const json& payload) {
  Skeleton skeleton = skeletonFrom(payload.at("skeleton"));
  TrainingSettings settings = settingsFrom(payload.at("settings"));
  const json& joints = payload.at("joints");
  const int n = skeleton.jointCount();
  if (static_cast<int>(joints.size()) != n) {
    throw std::invalid_argument(fmt::format("{} joint entries for {} joints", joints.size(), n));
  }
  JointMask mask{std::vector<bool>(n, false)};
  std::vector<Vocabulary> vocabularies(n);
  std::vector<TransitionGraph> graphs(n);
  std::vector<JointTrainingStats> stats(n);
  std::vector<std::vector<InfluenceDiagram::CountEntry>> influence(n);
  std::vector<int> stateCounts(n, 0);
  for (int j = 0; j < n; ++j) {
    const json& entry = joints[j];
    const std::string& name = skeleton.joints[j].name;
    if (entry.at("name").get<std::string>() != name) {
      throw std::invalid_argument(fmt::format("joint entry {} is not '{}'", j, name));
    }
    mask.modelled[j] = entry.at("modelled").get<bool>();
    if (!mask.modelled[j]) continue;
    try {
      const json& stateList = arrayAtMost(entry.at("states"), kMaxModelStatesPerJoint, "states");
      std::vector<Eigen::Quaterniond> states;
      states.reserve(stateList.size());
      for (const json& q : stateList) {
        if (!q.is_array() || q.size() != 4)
          throw std::invalid_argument("a state is not [w, x, y, z]");
        states.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                            q[3].get<double>());
      }
      std::vector<std::string> labels;
      if (entry.contains("labels")) labels = entry["labels"].get<std::vector<std::string>>();
      vocabularies[j] = Vocabulary(std::move(states), std::move(labels));
      if (vocabularies[j].empty()) throw std::invalid_argument("no states");
      stateCounts[j] = vocabularies[j].size();
      const json& transitionList =
          arrayAtMost(entry.at("transitions"), kMaxModelEdgesPerJoint, "transitions");
      std::vector<Transition> counts;
      counts.reserve(transitionList.size());
      for (const json& t : transitionList) {
        if (!t.is_array() || t.size() != 3)
          throw std::invalid_argument("a transition is not [from, to, count]");
        counts.push_back({anyInt(t[0], "transition source"), anyInt(t[1], "transition target"),
                          integerIn(t[2], 0, kMaxModelCount, "transition count"), 0});
      }
      const std::vector<std::vector<int>> bridges =
          settings.transitions.bridgeMass > 0.0
              ? kinematicBridges(vocabularies[j], settings.transitions.bridgeNearest)
              : std::vector<std::vector<int>>{};
      graphs[j] =
          TransitionGraph::fromCounts(stateCounts[j], counts, settings.transitions, bridges);
      const json& influenceList =
          arrayAtMost(entry.at("influence"), kMaxModelEdgesPerJoint, "influence entries");
      influence[j].reserve(influenceList.size());
      for (const json& e : influenceList) {
        if (!e.is_array() || e.size() != 3)
          throw std::invalid_argument("an influence entry is not [q, r, count]");
        influence[j].push_back({anyInt(e[0], "influence parent state"),
                                anyInt(e[1], "influence child state"),
                                integerIn(e[2], 0, kMaxModelCount, "influence count")});
      }
      JointTrainingStats& st = stats[j];
      st.isStatic = entry.at("static").get<bool>();
      constexpr std::int64_t kMaxSamples = std::numeric_limits<std::int64_t>::max();
      st.samples = integerIn(entry.at("samples"), 0, kMaxSamples, "samples");
      const json& error = entry.at("error");
      st.error = {error.at("mean_deg").get<double>(), error.at("p95_deg").get<double>(),
                  error.at("max_deg").get<double>(),
                  integerIn(error.at("samples"), 0, kMaxSamples, "error samples")};
    } catch (const std::exception& e) {
      throw std::invalid_argument(fmt::format("joint '{}': {}", name, e.what()));
    }
  }
  InfluenceTopology topology;
  for (const json& parent : arrayAtMost(payload.at("topology"), kMaxModelJoints, "topology")) {
    topology.parent.push_back(anyInt(parent, "topology parent"));
  }
  topology.validate(skeleton, mask);
  InfluenceDiagram diagram = InfluenceDiagram::fromCounts(topology, influence, stateCounts);
  return GrammarModel(std::move(skeleton), std::move(mask), std::move(vocabularies),
                      std::move(graphs), std::move(diagram), std::move(stats), std::move(settings));
}

std::string_view nextLine(std::string_view text, std::size_t& at) {
  const std::size_t end = text.find('\n', at);
  if (end == std::string_view::npos) {
    const std::string_view rest = text.substr(at);
    at = text.size();
    return rest;
  }
  const std::string_view line = text.substr(at, end - at);
  at = end + 1;
  return line;
}

}  // namespace

std::string formatGrammarModel(const GrammarModel& model) {
  const std::string payload = payloadJson(model).dump();
  return fmt::format("{} {}\nbytes {} fnv1a64 {:016x}\n{}", kMagic, kGrammarModelFormatVersion,
                     payload.size(), fnv1a64(payload), payload);
}

void saveGrammarModel(const std::filesystem::path& path, const GrammarModel& model) {
  writeFileAtomically(path, formatGrammarModel(model));
}

GrammarModel loadGrammarModel(const std::filesystem::path& path) {
  const std::string text = readWholeFile(path, kMaxGrammarModelBytes);
  return parseGrammarModel(std::as_bytes(std::span(text)), path.string());
}

GrammarModel parseGrammarModel(std::span<const std::byte> contents, const std::string& file,
                               ChecksumPolicy checksumPolicy) {
  if (contents.size() > kMaxGrammarModelBytes) {
    throw FileError(
        file, 0,
        fmt::format("{} bytes, over the limit of {}", contents.size(), kMaxGrammarModelBytes));
  }
  const std::string_view text(reinterpret_cast<const char*>(contents.data()), contents.size());
  std::size_t at = 0;
  const std::string_view first = nextLine(text, at);
  if (first.substr(0, kMagic.size()) != kMagic || first.size() < kMagic.size() + 2 ||
      first[kMagic.size()] != ' ') {
    throw FileError(file, 1, "not a Chaoreo grammar model (expected 'CHAOREO-GRAMMAR <version>')");
  }
  int version = 0;
  const std::string_view versionText = first.substr(kMagic.size() + 1);
  const auto parsed =
      std::from_chars(versionText.data(), versionText.data() + versionText.size(), version);
  if (parsed.ec != std::errc() || parsed.ptr != versionText.data() + versionText.size()) {
    throw FileError(file, 1, fmt::format("bad format version '{}'", versionText));
  }
  if (version < kOldestGrammarModelFormatVersion) {
    throw FileError(file, 1,
                    fmt::format("format version {} is older than this Chaoreo reads ({}); "
                                "retrain the model",
                                version, kOldestGrammarModelFormatVersion));
  }
  if (version > kGrammarModelFormatVersion) {
    throw FileError(file, 1,
                    fmt::format("format version {} is newer than this Chaoreo reads ({}); "
                                "update Chaoreo",
                                version, kGrammarModelFormatVersion));
  }
  const std::string line2(nextLine(text, at));
  unsigned long long bytes = 0;
  unsigned long long checksum = 0;
  char extra = 0;
  if (std::sscanf(line2.c_str(), "bytes %llu fnv1a64 %16llx%c", &bytes, &checksum, &extra) != 2) {
    throw FileError(file, 2, "bad header line (expected 'bytes <n> fnv1a64 <hex>')");
  }
  const std::string_view payload = std::string_view(text).substr(at);
  if (payload.size() < bytes) {
    throw FileError(file, 0,
                    fmt::format("truncated: payload has {} of {} bytes", payload.size(), bytes));
  }
  if (payload.size() > bytes) {
    throw FileError(
        file, 0,
        fmt::format("corrupt: {} bytes after the declared payload", payload.size() - bytes));
  }
  if (checksumPolicy == ChecksumPolicy::Verify && fnv1a64(payload) != checksum) {
    throw FileError(file, 0, "corrupt: payload checksum does not match");
  }
  // Nesting is refused before parsing (json_document.h): a payload of nested brackets must
  // not become a tree of millions of empty arrays before modelFrom sees it. The payload
  // starts on line 3.
  const json document = parseJsonDocument(
      payload, file, {.maxBytes = kMaxGrammarModelBytes, .maxDepth = kMaxModelJsonDepth}, "model",
      3);
  try {
    return modelFrom(document);
  } catch (const std::exception& e) {
    throw FileError(file, 0, fmt::format("corrupt model: {}", e.what()));
  }
}

}  // namespace chaoreo
