#pragma once
// The memory of the search: at most `capacity` nodes at any moment (storage grows on demand
// and never past the bound, freed slots are reused), so the bound on nodes held is a hard one (docs/search.md, "Memory bound"). Nodes are found by body state
// (duplicate detection), the open list is ordered by f, and leaves can be forgotten worst-f
// first in the manner of SMA* (Russell 1992): a forgotten node's f is backed up into its
// parent, and a closed parent whose children are all forgotten is re-opened with that f, so
// the search can regenerate what it dropped.

#include <cstdint>
#include <limits>
#include <set>
#include <span>
#include <unordered_set>
#include <vector>

#include "core/search/search_space.h"

namespace chaoreo {

class BoundedNodeStore {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  enum class Status : std::uint8_t { Free, Open, Closed };
  struct Node {
    int parent = -1;
    int children = 0;  // in memory
    int depth = 0;
    double g = 0.0;
    double h = 0.0;
    double f = 0.0;
    double forgottenF = kInfinity;  // least f of the children forgotten since the last expansion
    Status status = Status::Free;
    bool pinned = false;  // never forgotten (the start, the node being expanded, the best so far)
  };

  // Throws std::invalid_argument when capacity < 2.
  BoundedNodeStore(int capacity, int activeCount);

  int capacity() const { return capacity_; }
  int size() const { return live_; }
  int peak() const { return peak_; }
  long forgotten() const { return forgotten_; }
  const Node& node(int id) const { return nodes_[id]; }
  Node& node(int id) { return nodes_[id]; }
  std::span<const CompactState> state(int id) const;

  // The node holding `state`, or -1.
  int find(std::span<const CompactState> state);
  // A new open node; requires size() < capacity() and that `state` is not held yet.
  int add(std::span<const CompactState> state, int parent, double g, double h, double f);
  // Moves an open or childless closed node under a new parent with a better g; it (re)opens.
  void reparent(int id, int parent, double g, double f);

  bool hasOpen() const { return !open_.empty(); }
  // Removes and returns the open node of least f (ties: larger g, i.e. deeper), now closed.
  int popBest();
  // Brackets the expansion of a popped node: while it expands, forgetting its children does not
  // re-open it. At the end a childless node is re-opened with its backed-up f when it forgot
  // some successors, or else becomes a dead leaf (first in line to be forgotten).
  void beginExpansion(int id);
  void endExpansion(int id);

  // Frees one node to make room for a newcomer of f `incomingF`: a dead leaf first, else the
  // open leaf of greatest f if that f exceeds incomingF. Returns false when nothing may go
  // (then the newcomer is the one to forget). `anyForgettable` tells whether anything could be
  // forgotten at all (false: memory is all pinned nodes and their ancestors).
  bool makeRoom(double incomingF, bool& anyForgettable);
  // Counts a newcomer that was not stored and backs its f up into `parent`.
  void forgetNewcomer(int parent, double f);

 private:
  struct OpenKey {
    double f;
    double g;
    int id;
    bool operator<(const OpenKey& o) const {
      if (f != o.f) return f < o.f;
      if (g != o.g) return g > o.g;
      return id < o.id;
    }
  };
  struct StateHash {
    const BoundedNodeStore* store;
    std::size_t operator()(int id) const;
  };
  struct StateEqual {
    const BoundedNodeStore* store;
    bool operator()(int a, int b) const;
  };
  std::span<const CompactState> slot(int id) const;  // id -1: the probe slot
  void erase(int id);   // forgets a leaf and backs its f up into its parent
  void settle(int id);  // a closed node that has no child left: re-open it or mark it dead
  void open(int id);
  void closeOpen(int id);

  int capacity_;
  int activeCount_;
  std::vector<Node> nodes_;
  std::vector<CompactState> states_;  // one row of activeCount per node id
  std::vector<CompactState> probe_;   // the state being looked up (id -1 in the index)
  std::vector<int> freeIds_;
  std::unordered_set<int, StateHash, StateEqual> index_;
  std::set<OpenKey> open_;
  std::set<std::pair<double, int>> dead_;  // closed leaves with nothing forgotten, by f
  int expanding_ = -1;
  int live_ = 0;
  int peak_ = 0;
  long forgotten_ = 0;
};

}  // namespace chaoreo
