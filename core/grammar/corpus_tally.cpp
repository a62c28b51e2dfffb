#include "core/grammar/corpus_tally.h"

#include <mutex>

#include "core/grammar/clip_pass.h"

namespace chaoreo {

CorpusTally CorpusTallyJob::run() const {
  const std::vector<Vocabulary>& vocab = *vocabularies;
  const int n = static_cast<int>(vocab.size());
  std::vector<int> modelled;
  for (int j = 0; j < n; ++j) {
    if (!vocab[j].empty()) modelled.push_back(j);
  }
  const auto emptyTally = [&] {
    CorpusTally tally;
    tally.transitions.resize(n);
    tally.influence.resize(n);
    for (int j : modelled) {
      tally.transitions[j] = PairCounts(vocab[j].size(), vocab[j].size());
      const int p = topology->parent[j];
      if (p >= 0) tally.influence[j] = PairCounts(vocab[p].size(), vocab[j].size());
    }
    return tally;
  };
  const int workers = std::max(1, threads);
  std::vector<CorpusTally> tallies;
  for (int w = 0; w < workers; ++w) tallies.push_back(emptyTally());
  // Per worker, the states of the clip it holds, per joint (reused from clip to clip).
  std::vector<std::vector<std::vector<int>>> states(workers, std::vector<std::vector<int>>(n));
  const bool countStays = selfLoops == SelfLoopPolicy::Counted;
  std::mutex reportMutex;

  ClipPass pass;
  pass.source = source;
  pass.threads = workers;
  pass.order = ClipOrder::AsRead;
  pass.only = usable;
  pass.use = [&](std::size_t index, const ClipReading* reading, const std::string& problem,
                 int worker) {
    if (progress) progress->check();
    const Clip* clip = reading ? reading->whole() : nullptr;  // AsRead: whole clips
    if (!clip) {
      const std::lock_guard lock(reportMutex);
      if (onClip) onClip(index, -1, problem);
      return;
    }
    CorpusTally& tally = tallies[worker];
    const int frames = clip->motion.frameCount();
    for (int j : modelled) {
      std::vector<int>& sequence = states[worker][j];
      sequence.resize(static_cast<std::size_t>(frames));
      const std::span<const Eigen::Quaterniond> rotations = clip->motion.rotations(j);
      // From the previous frame's state: the joint mostly stays or moves next door.
      int hint = -1;
      for (int f = 0; f < frames; ++f) {
        hint = vocab[j].nearest(rotations[f].normalized(), hint);
        sequence[f] = hint;
      }
      PairCounts& transitions = tally.transitions[j];
      for (int f = 1; f < frames; ++f) {
        const int from = sequence[f - 1];
        const int to = sequence[f];
        if (from == to && !countStays) continue;  // a run collapses to one visit
        transitions.add(from, to);
      }
    }
    for (int j : modelled) {
      const int p = topology->parent[j];
      if (p < 0) continue;
      const std::vector<int>& parent = states[worker][p];
      const std::vector<int>& child = states[worker][j];
      PairCounts& influence = tally.influence[j];
      for (int f = 0; f < frames; ++f) influence.add(parent[f], child[f]);
    }
    const std::lock_guard lock(reportMutex);
    if (onClip) onClip(index, frames, {});
  };
  pass.run();

  CorpusTally total = std::move(tallies[0]);
  for (int w = 1; w < workers; ++w) {
    for (int j : modelled) {
      total.transitions[j].merge(tallies[w].transitions[j]);
      if (topology->parent[j] >= 0) total.influence[j].merge(tallies[w].influence[j]);
    }
  }
  return total;
}

std::vector<Transition> transitionCounts(const PairCounts& counts) {
  std::vector<Transition> out;
  for (const PairCounts::Entry& e : counts.entries()) out.push_back({e.row, e.column, e.count, 0});
  return out;
}

std::vector<InfluenceDiagram::CountEntry> influenceCounts(const PairCounts& counts) {
  std::vector<InfluenceDiagram::CountEntry> out;
  for (const PairCounts::Entry& e : counts.entries()) out.push_back({e.row, e.column, e.count});
  return out;
}

}  // namespace chaoreo
