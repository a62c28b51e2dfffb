#pragma once
// A joint's vocabulary Q^lambda: the finite set of orientations the joint is allowed to take
// (the seed's hand-made library, learned here and editable). States are indexed 0..size()-1.
// Snapping uses a k-d tree (nanoflann) over canonicalised quaternions (w >= 0), queried with
// q and -q, so it is exact for the sign-invariant metric, in O(log size) per query.

#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace chaoreo {

struct VocabularyIndex;  // the k-d tree; private to vocabulary.cpp

// Result of snapping one rotation.
struct Snap {
  int state = -1;
  double angle = 0;  // geodesic angle to the state, radians
};

class Vocabulary {
 public:
  Vocabulary();  // empty: snap() throws
  // States are normalised and canonicalised (w >= 0). `labels` is empty or one per state.
  // Throws std::invalid_argument for a zero quaternion, a non-finite value or a label count
  // that does not match.
  explicit Vocabulary(std::vector<Eigen::Quaterniond> states, std::vector<std::string> labels = {});
  ~Vocabulary();
  Vocabulary(const Vocabulary&);
  Vocabulary& operator=(const Vocabulary&);
  Vocabulary(Vocabulary&&) noexcept;
  Vocabulary& operator=(Vocabulary&&) noexcept;

  int size() const { return static_cast<int>(states_.size()); }
  bool empty() const { return states_.empty(); }
  const Eigen::Quaterniond& state(int index) const { return states_.at(index); }
  std::span<const Eigen::Quaterniond> states() const { return states_; }
  // "" when the state has no label.
  const std::string& label(int index) const;
  bool hasLabels() const { return !labels_.empty(); }

  // The nearest state to `q` (or, equally, to -q). Throws std::logic_error when empty.
  int nearest(const Eigen::Quaterniond& q) const;
  // The same state, found faster when `hint` is at or near it: the search starts with the
  // hint's distance as its radius (k-means passes each sample's previous centre).
  int nearest(const Eigen::Quaterniond& q, int hint) const;
  Snap snap(const Eigen::Quaterniond& q) const;

  // Editing (what the dancer does to a learned vocabulary). Each rebuilds the k-d tree.
  // Indices of later states shift down on removal: graphs trained on the old indices are stale.
  int addState(const Eigen::Quaterniond& q, std::string label = {});
  void removeState(int index);
  void setState(int index, const Eigen::Quaterniond& q);
  void setLabel(int index, std::string label);

 private:
  void rebuildIndex();

  std::vector<Eigen::Quaterniond> states_;
  std::vector<std::string> labels_;
  std::unique_ptr<VocabularyIndex> index_;
};

}  // namespace chaoreo
