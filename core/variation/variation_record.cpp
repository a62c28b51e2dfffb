#include "core/variation/variation_record.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <limits>
#include <stdexcept>

#include "core/io/atomic_file_set.h"
#include "core/io/bvh_document.h"
#include "core/io/file_error.h"
#include "core/io/json_document.h"
#include "core/io/output_lock.h"
#include "core/io/text_file.h"
#include "core/util/checksum.h"

namespace chaoreo {

namespace {

using nlohmann::json;

json vectorToJson(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

const json& field(const json& object, const char* name, const std::string& where) {
  if (!object.is_object()) throw std::invalid_argument(fmt::format("{} must be an object", where));
  const auto it = object.find(name);
  if (it == object.end()) throw std::invalid_argument(fmt::format("{} has no \"{}\"", where, name));
  return *it;
}

double number(const json& object, const char* name, const std::string& where) {
  const json& v = field(object, name, where);
  if (!v.is_number())
    throw std::invalid_argument(fmt::format("{}.{} must be a number", where, name));
  return v.get<double>();
}

int integer(const json& object, const char* name, const std::string& where) {
  const json& v = field(object, name, where);
  if (!v.is_number_integer() || v.get<long long>() < std::numeric_limits<int>::min() ||
      v.get<long long>() > std::numeric_limits<int>::max() ||
      (v.is_number_unsigned() && v.get<unsigned long long>() > std::numeric_limits<int>::max())) {
    throw std::invalid_argument(fmt::format("{}.{} must be an integer", where, name));
  }
  return v.get<int>();
}

std::string text(const json& object, const char* name, const std::string& where) {
  const json& v = field(object, name, where);
  if (!v.is_string())
    throw std::invalid_argument(fmt::format("{}.{} must be a string", where, name));
  return v.get<std::string>();
}

Eigen::Vector3d vector3(const json& object, const char* name, const std::string& where) {
  const json& v = field(object, name, where);
  if (!v.is_array() || v.size() != 3 ||
      !std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_number(); })) {
    throw std::invalid_argument(fmt::format("{}.{} must be an array of 3 numbers", where, name));
  }
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

// An optional checksum written as 16 hex digits.
std::optional<std::uint64_t> checksumField(const json& object, const char* name,
                                           const std::string& where) {
  const auto it = object.find(name);
  if (it == object.end()) return std::nullopt;
  const std::string hex = it->is_string() ? it->get<std::string>() : "";
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), value, 16);
  if (hex.size() != 16 || ec != std::errc() || end != hex.data() + hex.size()) {
    throw std::invalid_argument(fmt::format("{}.{} must be 16 hex digits", where, name));
  }
  return value;
}

}  // namespace

std::filesystem::path variationSidecarPath(const std::filesystem::path& bvhPath) {
  std::filesystem::path sidecar = bvhPath;
  sidecar += ".variation.json";
  return sidecar;
}

json variationToJson(const VariationRecord& r) {
  const VariationSettings& s = r.settings;
  json transitions = json::array();
  for (const auto& t : r.transitions) {
    transitions.push_back({{"index", t.index},
                           {"from", t.from},
                           {"to", t.to},
                           {"score", t.difference.score},
                           {"position_term", t.difference.positionTerm},
                           {"rotation_term", t.difference.rotationTerm},
                           {"jarring", t.jarring}});
  }
  const auto jarring = std::count_if(r.transitions.begin(), r.transitions.end(),
                                     [](const AbruptTransition& t) { return t.jarring; });
  json document{
      {"format", kVariationFormat},
      {"version", kVariationFormatVersion},
      {"source", {{"path", r.sourcePath}, {"frames", r.sourceFrames}, {"frame_time", r.frameTime}}},
      {"system",
       {{"name", chaoticSystemName(s.system.kind)},
        {"parameters",
         json::array({s.system.parameters[0], s.system.parameters[1], s.system.parameters[2]})}}},
      {"initial_condition", vectorToJson(s.initialCondition)},
      {"perturbation", vectorToJson(s.perturbation)},
      {"integration",
       {{"step", s.integration.step},
        {"transient_steps", s.integration.transientSteps},
        {"stride", s.integration.stride}}},
      {"mapping", cellMappingName(s.mapping)},
      {"projection", projectionName(s.projection)},
      {"length", static_cast<int>(r.order.size())},
      {"placement", placementName(s.placement)},
      {"scoring",
       {{"rotation_weight", s.scoring.distance.rotationWeight},
        {"jarring_threshold", s.scoring.jarringThreshold}}},
      {"order", r.order},
      {"transition_count", r.transitions.size()},
      {"jarring_count", jarring},
      {"transitions", transitions}};
  if (!r.music.is_null()) document["music"] = r.music;
  if (r.sourceChecksum) document["source"]["fnv1a64"] = fmt::format("{:016x}", *r.sourceChecksum);
  if (r.bvhChecksum) document["bvh_fnv1a64"] = fmt::format("{:016x}", *r.bvhChecksum);
  return document;
}

VariationRecord variationFromJson(const json& j) {
  const std::string top = "the variation";
  if (text(j, "format", top) != kVariationFormat) {
    throw std::invalid_argument(fmt::format("format is not \"{}\"", kVariationFormat));
  }
  if (const int version = integer(j, "version", top); version != kVariationFormatVersion) {
    throw std::invalid_argument(fmt::format("version {} is not supported (this build reads {})",
                                            version, kVariationFormatVersion));
  }
  VariationRecord r;
  const json& source = field(j, "source", top);
  r.sourcePath = text(source, "path", "source");
  r.sourceFrames = integer(source, "frames", "source");
  r.frameTime = number(source, "frame_time", "source");
  if (r.sourceFrames < 1 || r.sourceFrames > kMaxBvhFrames)
    throw std::invalid_argument(fmt::format("source.frames must be 1..{}", kMaxBvhFrames));

  VariationSettings& s = r.settings;
  const json& system = field(j, "system", top);
  const auto kind = chaoticSystemFromName(text(system, "name", "system"));
  if (!kind) throw std::invalid_argument("system.name must be \"rossler\" or \"lorenz\"");
  s.system.kind = *kind;
  const json& parameters = field(system, "parameters", "system");
  if (!parameters.is_array() || parameters.size() != 3 ||
      !std::all_of(parameters.begin(), parameters.end(),
                   [](const json& e) { return e.is_number(); })) {
    throw std::invalid_argument("system.parameters must be an array of 3 numbers");
  }
  for (int i = 0; i < 3; ++i) s.system.parameters[i] = parameters[i].get<double>();
  s.initialCondition = vector3(j, "initial_condition", top);
  s.perturbation = vector3(j, "perturbation", top);
  const json& integration = field(j, "integration", top);
  s.integration.step = number(integration, "step", "integration");
  s.integration.transientSteps = integer(integration, "transient_steps", "integration");
  s.integration.stride = integer(integration, "stride", "integration");
  const auto mapping = cellMappingFromName(text(j, "mapping", top));
  if (!mapping) throw std::invalid_argument("mapping must be nearest3d, nearest2d or dabby");
  s.mapping = *mapping;
  const auto projection = projectionFromName(text(j, "projection", top));
  if (!projection) throw std::invalid_argument("projection must be xy, xz or yz");
  s.projection = *projection;
  s.length = integer(j, "length", top);
  // Optional: sidecars written before travel placement existed were played as captured.
  s.placement = Placement::Absolute;
  if (j.contains("placement")) {
    const auto placement = placementFromName(text(j, "placement", top));
    if (!placement) throw std::invalid_argument("placement must be travel or absolute");
    s.placement = *placement;
  }
  const json& scoring = field(j, "scoring", top);
  s.scoring.distance.rotationWeight = number(scoring, "rotation_weight", "scoring");
  s.scoring.jarringThreshold = number(scoring, "jarring_threshold", "scoring");
  if (auto problem = s.validate()) throw std::invalid_argument(*problem);

  const json& order = field(j, "order", top);
  if (!order.is_array()) throw std::invalid_argument("order must be an array");
  if (order.size() > static_cast<std::size_t>(kMaxBvhFrames))
    throw std::invalid_argument(fmt::format("order has over {} entries", kMaxBvhFrames));
  r.order.reserve(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (!order[i].is_number_integer() || order[i].get<long long>() < 0 ||
        order[i].get<long long>() >= r.sourceFrames) {
      throw std::invalid_argument(
          fmt::format("order[{}] must be a source frame index 0..{}", i, r.sourceFrames - 1));
    }
    r.order.push_back(order[i].get<int>());
  }
  if (static_cast<int>(r.order.size()) != *s.length) {
    throw std::invalid_argument(
        fmt::format("order has {} entries but length is {}", r.order.size(), *s.length));
  }

  const json& transitions = field(j, "transitions", top);
  if (!transitions.is_array()) throw std::invalid_argument("transitions must be an array");
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    const std::string where = fmt::format("transitions[{}]", i);
    const json& e = transitions[i];
    AbruptTransition t;
    t.index = integer(e, "index", where);
    t.from = integer(e, "from", where);
    t.to = integer(e, "to", where);
    t.difference.score = number(e, "score", where);
    t.difference.positionTerm = number(e, "position_term", where);
    t.difference.rotationTerm = number(e, "rotation_term", where);
    const json& jarring = field(e, "jarring", where);
    if (!jarring.is_boolean())
      throw std::invalid_argument(where + ".jarring must be true or false");
    t.jarring = jarring.get<bool>();
    if (t.index < 1 || t.index >= static_cast<int>(r.order.size()) ||
        r.order[t.index - 1] != t.from || r.order[t.index] != t.to || t.to == t.from + 1) {
      throw std::invalid_argument(where +
                                  " does not match the order (from/to must be order[index-1] "
                                  "and order[index], and not consecutive)");
    }
    if (!r.transitions.empty() && t.index <= r.transitions.back().index) {
      throw std::invalid_argument(where + ".index is not after the previous transition's");
    }
    r.transitions.push_back(t);
  }
  if (const auto music = j.find("music"); music != j.end()) {
    if (!music->is_object()) throw std::invalid_argument("music must be an object");
    r.music = *music;
  }
  // Every jump in the order is a transition (findAbruptTransitions): a sidecar that lists fewer
  // would make `smooth` fill nothing and succeed.
  std::size_t listed = 0;
  for (std::size_t i = 1; i < r.order.size(); ++i) {
    if (r.order[i] == r.order[i - 1] + 1) continue;
    if (listed < r.transitions.size() && r.transitions[listed].index == static_cast<int>(i)) {
      ++listed;
      continue;
    }
    throw std::invalid_argument(fmt::format(
        "order jumps from {} to {} at index {} but transitions has no entry for it (every jump "
        "in the order is a transition)",
        r.order[i - 1], r.order[i], i));
  }
  r.sourceChecksum = checksumField(source, "fnv1a64", "source");
  r.bvhChecksum = checksumField(j, "bvh_fnv1a64", top);
  return r;
}

void saveVariationRecord(const std::filesystem::path& path, const VariationRecord& record) {
  writeFileAtomically(path, variationToJson(record).dump(2) + "\n");
}

void saveVariationWithBvh(const std::filesystem::path& bvhPath, std::string_view bvhText,
                          VariationRecord record) {
  record.bvhChecksum = fnv1a64(bvhText);
  const std::string sidecar = variationToJson(record).dump(2) + "\n";
  const OutputLock lock(bvhPath);
  const PendingFile files[] = {{bvhPath, bvhText}, {variationSidecarPath(bvhPath), sidecar}};
  writeFileSetAtomically(files);
}

std::optional<std::string> variationFilesMismatch(const VariationRecord& record,
                                                  const std::filesystem::path& bvhPath) {
  std::error_code ec;
  if (record.sourceChecksum && std::filesystem::exists(record.sourcePath, ec) &&
      fnv1a64(readWholeFile(record.sourcePath)) != *record.sourceChecksum) {
    return fmt::format("the source {} has changed since the variation was made from it",
                       record.sourcePath);
  }
  if (record.bvhChecksum && std::filesystem::exists(bvhPath, ec) &&
      fnv1a64(readWholeFile(bvhPath)) != *record.bvhChecksum) {
    return fmt::format(
        "{} is not the BVH its sidecar was written with (another vary wrote one of them, or "
        "one was edited)",
        bvhPath.string());
  }
  return std::nullopt;
}

VariationRecord parseVariationRecord(std::string_view text, const std::string& fileName) {
  const json document = parseJsonDocument(
      text, fileName, {.maxBytes = kMaxInputFileBytes, .maxDepth = kMaxVariationJsonDepth},
      "variation");
  try {
    return variationFromJson(document);
  } catch (const std::invalid_argument& e) {
    throw FileError(fileName, 0, e.what());
  } catch (const json::exception& e) {
    throw FileError(fileName, 0, e.what());
  }
}

VariationRecord loadVariationRecord(const std::filesystem::path& path) {
  return parseVariationRecord(readWholeFile(path), path.string());
}

}  // namespace chaoreo
