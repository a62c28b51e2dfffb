#include "core/grammar/vocabulary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <nanoflann.hpp>
#include <stdexcept>

#include "core/grammar/rotation_distance.h"

namespace chaoreo {

// nanoflann dataset adaptor over the canonical states, as 4-vectors (w, x, y, z).
struct VocabularyIndex {
  struct Points {
    std::vector<std::array<double, 4>> xyzw;
    std::size_t kdtree_get_point_count() const { return xyzw.size(); }
    double kdtree_get_pt(std::size_t index, std::size_t dim) const { return xyzw[index][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>,
                                                   Points, 4, std::uint32_t>;

  explicit VocabularyIndex(std::span<const Eigen::Quaterniond> states) {
    points.xyzw.reserve(states.size());
    for (const Eigen::Quaterniond& q : states) points.xyzw.push_back({q.w(), q.x(), q.y(), q.z()});
    tree = std::make_unique<Tree>(4, points, nanoflann::KDTreeSingleIndexAdaptorParams(8));
  }

  Points points;
  std::unique_ptr<Tree> tree;
};

namespace {

Eigen::Quaterniond checkedState(const Eigen::Quaterniond& q) {
  const double n = q.norm();
  if (!std::isfinite(n) || n < 1e-9) {
    throw std::invalid_argument("a vocabulary state must be a finite, non-zero quaternion");
  }
  return canonicalQuaternion(q);
}

const std::string kNoLabel;

}  // namespace

Vocabulary::Vocabulary() = default;
Vocabulary::~Vocabulary() = default;
Vocabulary::Vocabulary(Vocabulary&&) noexcept = default;
Vocabulary& Vocabulary::operator=(Vocabulary&&) noexcept = default;

Vocabulary::Vocabulary(const Vocabulary& other) : states_(other.states_), labels_(other.labels_) {
  rebuildIndex();
}

Vocabulary& Vocabulary::operator=(const Vocabulary& other) {
  if (this != &other) {
    states_ = other.states_;
    labels_ = other.labels_;
    rebuildIndex();
  }
  return *this;
}

Vocabulary::Vocabulary(std::vector<Eigen::Quaterniond> states, std::vector<std::string> labels)
    : states_(std::move(states)), labels_(std::move(labels)) {
  if (!labels_.empty() && labels_.size() != states_.size()) {
    throw std::invalid_argument(
        fmt::format("{} labels for {} vocabulary states", labels_.size(), states_.size()));
  }
  for (Eigen::Quaterniond& q : states_) q = checkedState(q);
  rebuildIndex();
}

void Vocabulary::rebuildIndex() {
  index_ = states_.empty() ? nullptr : std::make_unique<VocabularyIndex>(states_);
}

const std::string& Vocabulary::label(int index) const {
  if (index < 0 || index >= size()) throw std::out_of_range("vocabulary state index out of range");
  return labels_.empty() ? kNoLabel : labels_[index];
}

int Vocabulary::nearest(const Eigen::Quaterniond& q) const {
  return nearest(q, -1);
}

int Vocabulary::nearest(const Eigen::Quaterniond& q, int hint) const {
  if (!index_) throw std::logic_error("snap on an empty vocabulary");
  // The states are canonical (w >= 0) but q may be either sign, so the nearest of {q, -q}
  // over the canonical set is the sign-invariant nearest. One result set for both queries:
  // the second search is pruned by the first's best distance.
  std::uint32_t best = 0;
  double bestSquared = 0;
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&best, &bestSquared);
  const std::array<double, 4> plus{q.w(), q.x(), q.y(), q.z()};
  const std::array<double, 4> minus{-q.w(), -q.x(), -q.y(), -q.z()};
  if (hint >= 0 && hint < size()) {
    // The hint's squared distance summed as the tree's L2 adaptor sums it (w, x, y, z), so a
    // state is taken over the hint exactly when the tree finds it strictly closer.
    const std::array<double, 4>& s = index_->points.xyzw[static_cast<std::size_t>(hint)];
    double toPlus = 0, toMinus = 0;
    for (int d = 0; d < 4; ++d) {
      toPlus += (plus[d] - s[d]) * (plus[d] - s[d]);
      toMinus += (minus[d] - s[d]) * (minus[d] - s[d]);
    }
    result.addPoint(std::min(toPlus, toMinus), static_cast<std::uint32_t>(hint));
  }
  index_->tree->findNeighbors(result, plus.data(), nanoflann::SearchParams());
  index_->tree->findNeighbors(result, minus.data(), nanoflann::SearchParams());
  return static_cast<int>(best);
}

Snap Vocabulary::snap(const Eigen::Quaterniond& q) const {
  const int state = nearest(q);
  return Snap{state, geodesicAngle(states_[state], q.normalized())};
}

int Vocabulary::addState(const Eigen::Quaterniond& q, std::string label) {
  const Eigen::Quaterniond state = checkedState(q);
  if (!label.empty() && labels_.empty()) labels_.assign(states_.size(), std::string());
  states_.push_back(state);
  if (!labels_.empty()) labels_.push_back(std::move(label));
  rebuildIndex();
  return size() - 1;
}

void Vocabulary::removeState(int index) {
  if (index < 0 || index >= size()) throw std::out_of_range("vocabulary state index out of range");
  states_.erase(states_.begin() + index);
  if (!labels_.empty()) labels_.erase(labels_.begin() + index);
  rebuildIndex();
}

void Vocabulary::setState(int index, const Eigen::Quaterniond& q) {
  if (index < 0 || index >= size()) throw std::out_of_range("vocabulary state index out of range");
  states_[index] = checkedState(q);
  rebuildIndex();
}

void Vocabulary::setLabel(int index, std::string label) {
  if (index < 0 || index >= size()) throw std::out_of_range("vocabulary state index out of range");
  if (labels_.empty()) labels_.assign(states_.size(), std::string());
  labels_[index] = std::move(label);
}

}  // namespace chaoreo
