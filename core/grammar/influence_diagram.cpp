#include "core/grammar/influence_diagram.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

namespace chaoreo {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The left counterpart's name of a right-side joint, or "" when the name has no side.
// Handles "Right"/"right"/"R_"/"r_" prefixes, the CMU "rShldr" style (lower-case r before an
// upper-case letter) and "_R"/"_r" suffixes.
std::string leftCounterpart(const std::string& name) {
  const std::string low = lower(name);
  if (low.rfind("right", 0) == 0) {
    std::string left = name;
    left.replace(0, 5, name[0] == 'R' ? "Left" : (name[1] == 'I' ? "LEFT" : "left"));
    return left;
  }
  for (const std::string_view infix : {"_right", "_r_"}) {
    if (const auto at = low.find(infix); at != std::string::npos) {
      std::string left = name;
      const std::string original = name.substr(at, infix.size());
      std::string replacement = infix == "_right" ? "_Left" : "_L_";
      if (std::islower(static_cast<unsigned char>(original[1]))) replacement = lower(replacement);
      left.replace(at, infix.size(), replacement);
      return left;
    }
  }
  if (name.size() >= 2 && (name[0] == 'r' || name[0] == 'R') &&
      (std::isupper(static_cast<unsigned char>(name[1])) || name[1] == '_')) {
    std::string left = name;
    left[0] = name[0] == 'r' ? 'l' : 'L';
    return left;
  }
  return {};
}

}  // namespace

InfluenceTopology InfluenceTopology::fromSkeleton(const Skeleton& skeleton, const JointMask& mask) {
  InfluenceTopology topology;
  topology.parent.assign(skeleton.joints.size(), -1);
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (!mask.isModelled(j)) continue;
    int p = skeleton.joints[j].parent;
    while (p >= 0 && !mask.isModelled(p)) p = skeleton.joints[p].parent;
    topology.parent[j] = p;
  }
  return topology;
}

InfluenceTopology InfluenceTopology::mirrored(const Skeleton& skeleton, const JointMask& mask) {
  InfluenceTopology topology = fromSkeleton(skeleton, mask);
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (!mask.isModelled(j) || topology.parent[j] < 0) continue;
    const std::string left = leftCounterpart(skeleton.joints[j].name);
    if (left.empty()) continue;
    const std::optional<int> counterpart = skeleton.findJoint(left);
    if (counterpart && *counterpart != j && mask.isModelled(*counterpart)) {
      topology.parent[j] = *counterpart;
    }
  }
  return topology;
}

void InfluenceTopology::validate(const Skeleton& skeleton, const JointMask& mask) const {
  const int n = skeleton.jointCount();
  if (static_cast<int>(parent.size()) != n || static_cast<int>(mask.modelled.size()) != n) {
    throw std::invalid_argument(
        fmt::format("influence topology has {} entries and the mask {}, the skeleton {} joints",
                    parent.size(), mask.modelled.size(), n));
  }
  int roots = 0;
  for (int j = 0; j < n; ++j) {
    const std::string& name = skeleton.joints[j].name;
    if (!mask.isModelled(j)) {
      if (parent[j] != -1) {
        throw std::invalid_argument(
            fmt::format("influence topology: unmodelled joint '{}' has a parent", name));
      }
      continue;
    }
    if (parent[j] == -1) {
      ++roots;
      continue;
    }
    if (parent[j] < 0 || parent[j] >= n || !mask.isModelled(parent[j])) {
      throw std::invalid_argument(fmt::format(
          "influence topology: joint '{}' hangs from a missing or unmodelled joint", name));
    }
    // Walk up: a tree reaches the root in fewer than n steps.
    int steps = 0;
    for (int a = parent[j]; a != -1; a = parent[a]) {
      if (a == j || ++steps > n) {
        throw std::invalid_argument(
            fmt::format("influence topology: cycle through joint '{}'", name));
      }
    }
  }
  if (roots != 1) {
    throw std::invalid_argument(
        fmt::format("influence topology must have exactly one root, has {}", roots));
  }
}

std::vector<int> InfluenceTopology::children(int joint) const {
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(parent.size()); ++j) {
    if (parent[j] == joint) out.push_back(j);
  }
  return out;
}

int InfluenceTopology::root() const {
  // The root is the one joint that has children or is alone; unmodelled joints also have -1,
  // so look for a -1 joint that some joint hangs from, else the first -1 when nothing hangs.
  for (int j = 0; j < static_cast<int>(parent.size()); ++j) {
    if (parent[j] >= 0) {
      int a = parent[j];
      while (parent[a] != -1) a = parent[a];
      return a;
    }
  }
  // Nothing hangs from anything: a one-joint tree is the skeleton root (joint 0, parents
  // come first), if it is in the topology at all.
  return parent.empty() ? -1 : 0;
}

std::vector<int> InfluenceTopology::topologicalOrder() const {
  std::vector<int> order;
  const int r = root();
  if (r < 0) return order;
  order.push_back(r);
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (int c : children(order[i])) order.push_back(c);
  }
  return order;
}

InfluenceDiagram::Table InfluenceDiagram::buildTable(std::vector<CountEntry> counts,
                                                     int parentStates) {
  std::sort(counts.begin(), counts.end(), [](const CountEntry& a, const CountEntry& b) {
    return std::tie(a.parentState, a.childState) < std::tie(b.parentState, b.childState);
  });
  Table table;
  table.rowOffsets.assign(parentStates + 1, 0);
  std::vector<std::int64_t> rowTotals(parentStates, 0);
  for (const CountEntry& e : counts) {
    ++table.rowOffsets[e.parentState + 1];
    rowTotals[e.parentState] += e.count;
  }
  for (int q = 0; q < parentStates; ++q) table.rowOffsets[q + 1] += table.rowOffsets[q];
  table.entries.reserve(counts.size());
  for (const CountEntry& e : counts) {
    table.entries.push_back(
        {e.childState, e.count,
         static_cast<double>(e.count) / static_cast<double>(rowTotals[e.parentState])});
  }
  for (int q = 0; q < parentStates; ++q) {
    std::sort(table.entries.begin() + table.rowOffsets[q],
              table.entries.begin() + table.rowOffsets[q + 1],
              [](const ConditionalEntry& a, const ConditionalEntry& b) {
                return a.count != b.count ? a.count > b.count : a.childState < b.childState;
              });
  }
  return table;
}

InfluenceDiagram InfluenceDiagram::fromStates(
    const InfluenceTopology& topology, const std::vector<std::vector<std::vector<int>>>& states,
    std::span<const int> stateCounts) {
  const int n = static_cast<int>(topology.parent.size());
  if (static_cast<int>(states.size()) != n || static_cast<int>(stateCounts.size()) != n) {
    throw std::invalid_argument("influence diagram: one state list and size per joint needed");
  }
  std::vector<std::vector<CountEntry>> counts(n);
  for (int child = 0; child < n; ++child) {
    const int p = topology.parent[child];
    if (p < 0) continue;
    if (states[child].size() != states[p].size()) {
      throw std::invalid_argument("influence diagram: joints have different clip counts");
    }
    std::map<std::pair<int, int>, std::int64_t> pairs;
    for (std::size_t clip = 0; clip < states[child].size(); ++clip) {
      const std::vector<int>& c = states[child][clip];
      const std::vector<int>& q = states[p][clip];
      if (c.size() != q.size()) {
        throw std::invalid_argument("influence diagram: joints have different frame counts");
      }
      for (std::size_t f = 0; f < c.size(); ++f) ++pairs[{q[f], c[f]}];
    }
    for (const auto& [pair, k] : pairs) counts[child].push_back({pair.first, pair.second, k});
  }
  return fromCounts(topology, counts, stateCounts);
}

InfluenceDiagram InfluenceDiagram::fromCounts(
    const InfluenceTopology& topology, const std::vector<std::vector<CountEntry>>& countsPerJoint,
    std::span<const int> stateCounts) {
  const int n = static_cast<int>(topology.parent.size());
  if (static_cast<int>(countsPerJoint.size()) != n || static_cast<int>(stateCounts.size()) != n) {
    throw std::invalid_argument("influence diagram: one count list and size per joint needed");
  }
  InfluenceDiagram diagram;
  diagram.topology_ = topology;
  diagram.tables_.resize(n);
  for (int child = 0; child < n; ++child) {
    const int p = topology.parent[child];
    if (p < 0) {
      if (!countsPerJoint[child].empty()) {
        throw std::invalid_argument(
            fmt::format("influence diagram: joint {} has counts but no parent", child));
      }
      continue;
    }
    for (const CountEntry& e : countsPerJoint[child]) {
      if (e.parentState < 0 || e.parentState >= stateCounts[p] || e.childState < 0 ||
          e.childState >= stateCounts[child] || e.count <= 0) {
        throw std::invalid_argument(
            fmt::format("influence diagram: bad entry ({}, {}, {}) for joint {}", e.parentState,
                        e.childState, e.count, child));
      }
    }
    diagram.tables_[child] = buildTable(countsPerJoint[child], stateCounts[p]);
  }
  return diagram;
}

std::span<const ConditionalEntry> InfluenceDiagram::childGiven(int childJoint,
                                                               int parentState) const {
  if (childJoint < 0 || childJoint >= static_cast<int>(tables_.size()) ||
      topology_.parent[childJoint] < 0) {
    throw std::out_of_range("influence diagram: joint has no parent");
  }
  const Table& table = tables_[childJoint];
  if (parentState < 0 || parentState + 1 >= static_cast<int>(table.rowOffsets.size())) {
    throw std::out_of_range("influence diagram: parent state out of range");
  }
  return std::span(table.entries)
      .subspan(table.rowOffsets[parentState],
               table.rowOffsets[parentState + 1] - table.rowOffsets[parentState]);
}

double InfluenceDiagram::probability(int childJoint, int parentState, int childState) const {
  for (const ConditionalEntry& e : childGiven(childJoint, parentState)) {
    if (e.childState == childState) return e.probability;
  }
  return 0.0;
}

int InfluenceDiagram::entryCount(int childJoint) const {
  return static_cast<int>(tables_.at(childJoint).entries.size());
}

std::vector<InfluenceDiagram::CountEntry> InfluenceDiagram::counts(int childJoint) const {
  const Table& table = tables_.at(childJoint);
  std::vector<CountEntry> out;
  out.reserve(table.entries.size());
  for (int q = 0; q + 1 < static_cast<int>(table.rowOffsets.size()); ++q) {
    for (int i = table.rowOffsets[q]; i < table.rowOffsets[q + 1]; ++i) {
      out.push_back({q, table.entries[i].childState, table.entries[i].count});
    }
  }
  std::sort(out.begin(), out.end(), [](const CountEntry& a, const CountEntry& b) {
    return std::tie(a.parentState, a.childState) < std::tie(b.parentState, b.childState);
  });
  return out;
}

}  // namespace chaoreo
