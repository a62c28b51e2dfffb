#include "core/search/bounded_node_store.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <stdexcept>

namespace chaoreo {

BoundedNodeStore::BoundedNodeStore(int capacity, int activeCount)
    : capacity_(capacity),
      activeCount_(activeCount),
      probe_(static_cast<std::size_t>(activeCount)),
      index_(0, StateHash{this}, StateEqual{this}) {
  if (capacity < 2) throw std::invalid_argument("search: the node bound must be at least 2");
  // Storage grows on demand up to the bound (most searches need a small part of it).
  const std::size_t initial = static_cast<std::size_t>(std::min(capacity, 1024));
  nodes_.reserve(initial);
  states_.reserve(initial * activeCount);
  index_.reserve(initial);
}

std::span<const CompactState> BoundedNodeStore::slot(int id) const {
  if (id < 0) return probe_;
  return {states_.data() + static_cast<std::size_t>(id) * activeCount_,
          static_cast<std::size_t>(activeCount_)};
}

std::span<const CompactState> BoundedNodeStore::state(int id) const { return slot(id); }

std::size_t BoundedNodeStore::StateHash::operator()(int id) const {
  std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a, 64 bit
  for (CompactState s : store->slot(id)) {
    hash ^= s;
    hash *= 1099511628211ULL;
  }
  return static_cast<std::size_t>(hash);
}

bool BoundedNodeStore::StateEqual::operator()(int a, int b) const {
  const auto x = store->slot(a);
  const auto y = store->slot(b);
  return std::equal(x.begin(), x.end(), y.begin());
}

int BoundedNodeStore::find(std::span<const CompactState> state) {
  std::copy(state.begin(), state.end(), probe_.begin());
  const auto it = index_.find(-1);
  return it == index_.end() ? -1 : *it;
}

int BoundedNodeStore::add(std::span<const CompactState> state, int parent, double g, double h,
                          double f) {
  assert(live_ < capacity_);
  int id = 0;
  if (!freeIds_.empty()) {
    id = freeIds_.back();
    freeIds_.pop_back();
  } else {
    id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    states_.resize(states_.size() + static_cast<std::size_t>(activeCount_));
  }
  std::copy(state.begin(), state.end(), states_.begin() + static_cast<std::ptrdiff_t>(id) * activeCount_);
  Node& n = nodes_[id];
  n = Node{};
  n.parent = parent;
  n.depth = parent >= 0 ? nodes_[parent].depth + 1 : 0;
  n.g = g;
  n.h = h;
  n.f = f;
  if (parent >= 0) ++nodes_[parent].children;
  index_.insert(id);
  open(id);
  ++live_;
  peak_ = std::max(peak_, live_);
  return id;
}

void BoundedNodeStore::open(int id) {
  Node& n = nodes_[id];
  n.status = Status::Open;
  open_.insert({n.f, n.g, id});
}

void BoundedNodeStore::closeOpen(int id) {
  const Node& n = nodes_[id];
  open_.erase({n.f, n.g, id});
  nodes_[id].status = Status::Closed;
}

void BoundedNodeStore::reparent(int id, int parent, double g, double f) {
  Node& n = nodes_[id];
  assert(n.children == 0);
  if (n.status == Status::Open) {
    open_.erase({n.f, n.g, id});
  } else {
    dead_.erase({n.f, id});
  }
  const int oldParent = n.parent;
  n.parent = parent;
  n.depth = nodes_[parent].depth + 1;
  n.g = g;
  n.f = f;
  n.forgottenF = kInfinity;
  ++nodes_[parent].children;
  open(id);
  if (oldParent >= 0) {
    --nodes_[oldParent].children;
    if (oldParent != expanding_) settle(oldParent);
  }
}

int BoundedNodeStore::popBest() {
  const int id = open_.begin()->id;
  open_.erase(open_.begin());
  nodes_[id].status = Status::Closed;
  return id;
}

void BoundedNodeStore::settle(int id) {
  Node& n = nodes_[id];
  if (n.status != Status::Closed || n.children != 0) return;
  if (dead_.count({n.f, id}) != 0) return;
  if (n.forgottenF < kInfinity) {
    n.f = std::max(n.f, n.forgottenF);
    n.forgottenF = kInfinity;
    open(id);
  } else {
    dead_.insert({n.f, id});
  }
}

void BoundedNodeStore::erase(int id) {
  Node& n = nodes_[id];
  assert(n.children == 0 && !n.pinned);
  const bool wasOpen = n.status == Status::Open;
  if (wasOpen) {
    open_.erase({n.f, n.g, id});
  } else {
    dead_.erase({n.f, id});
  }
  index_.erase(id);
  const int parent = n.parent;
  const double f = n.f;
  n = Node{};
  freeIds_.push_back(id);
  --live_;
  ++forgotten_;
  if (parent < 0) return;
  Node& p = nodes_[parent];
  --p.children;
  // A dead leaf has nothing left to explore, so only an open leaf's f is worth backing up.
  if (wasOpen) p.forgottenF = std::min(p.forgottenF, f);
  if (parent != expanding_) settle(parent);
}

bool BoundedNodeStore::makeRoom(double incomingF, bool& anyForgettable) {
  anyForgettable = false;
  for (auto it = dead_.rbegin(); it != dead_.rend(); ++it) {
    if (nodes_[it->second].pinned) continue;
    anyForgettable = true;
    erase(it->second);
    return true;
  }
  for (auto it = open_.rbegin(); it != open_.rend(); ++it) {
    if (nodes_[it->id].pinned) continue;
    anyForgettable = true;
    if (it->f <= incomingF) return false;
    erase(it->id);
    return true;
  }
  return false;
}

void BoundedNodeStore::forgetNewcomer(int parent, double f) {
  ++forgotten_;
  Node& p = nodes_[parent];
  p.forgottenF = std::min(p.forgottenF, f);
}

void BoundedNodeStore::beginExpansion(int id) { expanding_ = id; }

void BoundedNodeStore::endExpansion(int id) {
  expanding_ = -1;
  settle(id);
}

}  // namespace chaoreo
