#include "core/grammar/grammar_model.h"

#include <fmt/format.h>

#include <stdexcept>

namespace chaoreo {

GrammarModel::GrammarModel(Skeleton skeleton, JointMask mask, std::vector<Vocabulary> vocabularies,
                           std::vector<TransitionGraph> graphs, InfluenceDiagram diagram,
                           std::vector<JointTrainingStats> stats, TrainingSettings settings)
    : skeleton_(std::move(skeleton)),
      mask_(std::move(mask)),
      vocabularies_(std::move(vocabularies)),
      graphs_(std::move(graphs)),
      diagram_(std::move(diagram)),
      stats_(std::move(stats)),
      settings_(std::move(settings)) {
  const auto n = static_cast<std::size_t>(skeleton_.jointCount());
  if (mask_.modelled.size() != n || vocabularies_.size() != n || graphs_.size() != n ||
      stats_.size() != n) {
    throw std::invalid_argument(fmt::format(
        "grammar model: {} joints but {} mask entries, {} vocabularies, {} graphs, {} stats", n,
        mask_.modelled.size(), vocabularies_.size(), graphs_.size(), stats_.size()));
  }
  for (std::size_t j = 0; j < n; ++j) {
    const std::string& name = skeleton_.joints[j].name;
    if (mask_.modelled[j]) {
      if (vocabularies_[j].empty()) {
        throw std::invalid_argument(
            fmt::format("grammar model: modelled joint '{}' has an empty vocabulary", name));
      }
      if (graphs_[j].stateCount() != vocabularies_[j].size()) {
        throw std::invalid_argument(
            fmt::format("grammar model: joint '{}' has {} states but its graph {}", name,
                        vocabularies_[j].size(), graphs_[j].stateCount()));
      }
    } else if (!vocabularies_[j].empty() || graphs_[j].stateCount() != 0) {
      throw std::invalid_argument(
          fmt::format("grammar model: unmodelled joint '{}' has a vocabulary or graph", name));
    }
  }
  diagram_.topology().validate(skeleton_, mask_);
  modelledJoints_ = diagram_.topology().topologicalOrder();
}

const Vocabulary& GrammarModel::vocabulary(int joint) const {
  if (!isModelled(joint)) {
    throw std::out_of_range(fmt::format("joint {} is not modelled by the grammar", joint));
  }
  return vocabularies_[joint];
}

const TransitionGraph& GrammarModel::graph(int joint) const {
  if (!isModelled(joint)) {
    throw std::out_of_range(fmt::format("joint {} is not modelled by the grammar", joint));
  }
  return graphs_[joint];
}

int GrammarModel::stateCount(int joint) const {
  return isModelled(joint) ? vocabularies_[joint].size() : 0;
}

int GrammarModel::snap(int joint, const Eigen::Quaterniond& q) const {
  return isModelled(joint) ? vocabularies_[joint].nearest(q) : kUnmodelledState;
}

std::vector<int> GrammarModel::snapPosture(const Posture& posture) const {
  if (static_cast<int>(posture.rotations.size()) != jointCount()) {
    throw std::invalid_argument(fmt::format("posture has {} joints, the grammar's skeleton {}",
                                            posture.rotations.size(), jointCount()));
  }
  std::vector<int> states(posture.rotations.size());
  for (int j = 0; j < jointCount(); ++j) states[j] = snap(j, posture.rotations[j]);
  return states;
}

const Eigen::Quaterniond& GrammarModel::stateRotation(int joint, int state) const {
  const Vocabulary& v = vocabulary(joint);
  if (state < 0 || state >= v.size()) {
    throw std::out_of_range(fmt::format("state {} of joint {} is out of range", state, joint));
  }
  return v.state(state);
}

Posture GrammarModel::postureOf(std::span<const int> bodyState, const Posture* fallback) const {
  if (static_cast<int>(bodyState.size()) != jointCount()) {
    throw std::invalid_argument("body state has the wrong joint count");
  }
  Posture posture = fallback ? *fallback : restPosture(skeleton_);
  posture.rotations.resize(jointCount(), Eigen::Quaterniond::Identity());
  for (int j = 0; j < jointCount(); ++j) {
    if (bodyState[j] == kUnmodelledState) {
      if (!fallback) posture.rotations[j] = Eigen::Quaterniond::Identity();
      continue;
    }
    posture.rotations[j] = stateRotation(j, bodyState[j]);
  }
  return posture;
}

long long GrammarModel::edgeCount() const {
  long long edges = 0;
  for (std::size_t j = 0; j < graphs_.size(); ++j) edges += graphs_[j].edgeCount();
  return edges;
}

}  // namespace chaoreo
