#include "tests/core/search/tiny_grammar.h"

#include <cmath>
#include <numbers>
#include <string>

namespace chaoreo::testing {

GrammarModel makeTinyGrammar(const std::vector<int>& stateCounts,
                             const std::vector<std::vector<std::vector<int>>>& sequences,
                             const TransitionPolicy& policy) {
  const int joints = static_cast<int>(stateCounts.size());
  Skeleton skeleton;
  for (int j = 0; j < joints; ++j) {
    Joint joint;
    joint.name = "joint" + std::to_string(j);
    joint.parent = j - 1;
    joint.offset = j == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0, 1, 0);
    skeleton.joints.push_back(joint);
  }
  const JointMask mask = JointMask::all(skeleton);
  std::vector<Vocabulary> vocabularies;
  std::vector<TransitionGraph> graphs;
  for (int j = 0; j < joints; ++j) {
    std::vector<Eigen::Quaterniond> states;
    for (int s = 0; s < stateCounts[j]; ++s) {
      states.emplace_back(Eigen::AngleAxisd(s * 20.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
    }
    vocabularies.emplace_back(states);
    graphs.push_back(TransitionGraph::fromSequences(stateCounts[j], sequences[j], policy));
  }
  InfluenceDiagram diagram = InfluenceDiagram::fromStates(
      InfluenceTopology::fromSkeleton(skeleton, mask), sequences, stateCounts);
  std::vector<JointTrainingStats> stats(static_cast<std::size_t>(joints));
  return GrammarModel(skeleton, mask, std::move(vocabularies), std::move(graphs), std::move(diagram),
                      std::move(stats), TrainingSettings{});
}

}  // namespace chaoreo::testing
