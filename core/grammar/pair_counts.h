#pragma once
// Counts of state pairs (a, b) for one joint, accumulated clip by clip when training streams
// its corpus: transitions q -> r between consecutive frames, or (parent state, child state)
// within a frame. A dense table while rows x columns is small (every vocabulary of up to
// ~500 states: one add is an increment), a hash map beyond, so memory follows the pairs seen.

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace chaoreo {

class PairCounts {
 public:
  PairCounts() = default;
  PairCounts(int rows, int columns);

  void add(int row, int column) {
    if (!dense_.empty()) {
      ++dense_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
               static_cast<std::size_t>(column)];
    } else {
      ++sparse_[key(row, column)];
    }
  }
  // Adds `other`'s counts (same shape); integer sums, so the order of merges does not matter.
  void merge(const PairCounts& other);

  struct Entry {
    int row = 0;
    int column = 0;
    std::int64_t count = 0;
  };
  // The non-zero counts sorted by (row, column).
  std::vector<Entry> entries() const;

 private:
  static std::uint64_t key(int row, int column) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(row)) << 32) |
           static_cast<std::uint32_t>(column);
  }

  int rows_ = 0;
  int columns_ = 0;
  std::vector<std::int64_t> dense_;
  std::unordered_map<std::uint64_t, std::int64_t> sparse_;
};

}  // namespace chaoreo
