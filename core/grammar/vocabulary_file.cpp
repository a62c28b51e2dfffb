#include "core/grammar/vocabulary_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/io/file_error.h"
#include "core/io/json_document.h"
#include "core/io/text_file.h"

namespace chaoreo {

namespace {
constexpr std::string_view kFormat = "chaoreo-vocabulary";
constexpr int kVersion = 1;
}  // namespace

VocabularySet vocabulariesOf(const GrammarModel& model) {
  VocabularySet set;
  for (int j : model.modelledJoints()) set[model.skeleton().joints[j].name] = model.vocabulary(j);
  return set;
}

void saveVocabularies(const std::filesystem::path& path, const VocabularySet& vocabularies) {
  nlohmann::ordered_json joints = nlohmann::ordered_json::object();
  for (const auto& [name, v] : vocabularies) {
    nlohmann::ordered_json states = nlohmann::ordered_json::array();
    for (int i = 0; i < v.size(); ++i) {
      const Eigen::Quaterniond& q = v.state(i);
      nlohmann::ordered_json state = {{"q", {q.w(), q.x(), q.y(), q.z()}}};
      if (!v.label(i).empty()) state["label"] = v.label(i);
      states.push_back(state);
    }
    joints[name] = {{"states", states}};
  }
  const nlohmann::ordered_json doc = {
      {"format", kFormat}, {"version", kVersion}, {"joints", joints}};
  writeFileAtomically(path, doc.dump(1) + "\n");
}

VocabularySet loadVocabularies(const std::filesystem::path& path) {
  const std::string file = path.string();
  const nlohmann::json doc = readJsonFile(
      path, {.maxBytes = kMaxInputFileBytes, .maxDepth = kMaxVocabularyJsonDepth}, "vocabulary");
  if (!doc.is_object() || doc.value("format", "") != kFormat) {
    throw FileError(file, 0,
                    fmt::format("not a vocabulary file (\"format\" must be \"{}\")", kFormat));
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() ||
      doc["version"] != kVersion) {
    throw FileError(
        file, 0, fmt::format("unsupported vocabulary version (this Chaoreo reads {})", kVersion));
  }
  if (!doc.contains("joints") || !doc["joints"].is_object()) {
    throw FileError(file, 0, "\"joints\" must be an object of joint name -> {\"states\": [...]}");
  }
  VocabularySet set;
  for (const auto& [name, entry] : doc["joints"].items()) {
    if (!entry.is_object() || !entry.contains("states") || !entry["states"].is_array() ||
        entry["states"].empty()) {
      throw FileError(file, 0,
                      fmt::format("joint '{}': \"states\" must be a non-empty array", name));
    }
    std::vector<Eigen::Quaterniond> states;
    std::vector<std::string> labels;
    bool anyLabel = false;
    int index = 0;
    const std::string& jointName = name;  // clang 14 cannot capture a structured binding
    for (const auto& state : entry["states"]) {
      const auto bad = [&](std::string_view why) {
        return FileError(file, 0, fmt::format("joint '{}', state {}: {}", jointName, index, why));
      };
      if (!state.is_object() || !state.contains("q") || !state["q"].is_array() ||
          state["q"].size() != 4) {
        throw bad("\"q\" must be [w, x, y, z]");
      }
      for (const auto& c : state["q"]) {
        if (!c.is_number()) throw bad("\"q\" must hold numbers");
      }
      states.emplace_back(state["q"][0].get<double>(), state["q"][1].get<double>(),
                          state["q"][2].get<double>(), state["q"][3].get<double>());
      if (states.back().norm() < 1e-9 || !std::isfinite(states.back().norm())) {
        throw bad("the quaternion is zero or not finite");
      }
      if (state.contains("label")) {
        if (!state["label"].is_string()) throw bad("\"label\" must be a string");
        labels.push_back(state["label"].get<std::string>());
        anyLabel = true;
      } else {
        labels.emplace_back();
      }
      ++index;
    }
    if (!anyLabel) labels.clear();
    set[name] = Vocabulary(std::move(states), std::move(labels));
  }
  return set;
}

}  // namespace chaoreo
