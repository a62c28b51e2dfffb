#include "core/project/project_variation_json.h"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>

#include "core/project/json_fields.h"
#include "core/project/project_json.h"

namespace chaoreo {

using nlohmann::json;
using namespace json_fields;

namespace {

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

}  // namespace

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

}  // namespace chaoreo
