#include "core/grammar/pair_counts.h"

#include <algorithm>
#include <stdexcept>

namespace chaoreo {

namespace {
// 2 MB of counts per table at most; 400-state vocabularies (the default bound) stay dense.
constexpr std::size_t kDenseLimit = std::size_t{1} << 18;
}  // namespace

PairCounts::PairCounts(int rows, int columns) : rows_(rows), columns_(columns) {
  if (rows < 0 || columns < 0) throw std::invalid_argument("negative pair table size");
  const std::size_t cells = static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns);
  if (cells > 0 && cells <= kDenseLimit) dense_.assign(cells, 0);
}

void PairCounts::merge(const PairCounts& other) {
  if (other.rows_ != rows_ || other.columns_ != columns_) {
    throw std::invalid_argument("merging pair counts of different shapes");
  }
  for (std::size_t i = 0; i < dense_.size(); ++i) dense_[i] += other.dense_[i];
  for (const auto& [k, n] : other.sparse_) sparse_[k] += n;
}

std::vector<PairCounts::Entry> PairCounts::entries() const {
  std::vector<Entry> out;
  if (!dense_.empty()) {
    for (std::size_t i = 0; i < dense_.size(); ++i) {
      if (dense_[i] == 0) continue;
      out.push_back({static_cast<int>(i / static_cast<std::size_t>(columns_)),
                     static_cast<int>(i % static_cast<std::size_t>(columns_)), dense_[i]});
    }
    return out;
  }
  out.reserve(sparse_.size());
  for (const auto& [k, n] : sparse_) {
    out.push_back({static_cast<int>(k >> 32), static_cast<int>(k & 0xFFFFFFFFu), n});
  }
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
    return a.row != b.row ? a.row < b.row : a.column < b.column;
  });
  return out;
}

}  // namespace chaoreo
