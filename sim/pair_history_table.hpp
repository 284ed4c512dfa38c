#pragma once
// Contact history carried across neighbour-list rebuilds, keyed by the particle-id pair.
// An open-addressing table rebuilt from scratch at every rebuild (no per-pair allocation).
// Dim values per pair; the first Odd of them are vectors seen from the first id and change
// sign with the pair's order (the shear displacement, a force on i), the rest do not.
#include <cstdint>
#include <vector>

namespace crater {

template <int Dim, int Odd = Dim>
class PairHistoryTable {
 public:
  void clear_and_reserve(std::size_t n) {
    std::size_t cap = 16;
    while (cap < 2 * n + 16) cap <<= 1;
    keys_.assign(cap, kEmpty);
    values_.resize(cap * Dim);
    mask_ = cap - 1;
  }
  // Stores shear as seen from `a` (the first id of the pair).
  void put(std::int64_t a, std::int64_t b, const double* shear) {
    bool flip = a > b;
    std::uint64_t k = key(flip ? b : a, flip ? a : b);
    std::size_t h = slot(k);
    keys_[h] = k;
    for (int d = 0; d < Dim; ++d) values_[h * Dim + d] = (flip && d < Odd) ? -shear[d] : shear[d];
  }
  // Writes the shear as seen from `a` and returns true if the pair had history.
  bool get(std::int64_t a, std::int64_t b, double* shear) const {
    if (keys_.empty()) return false;
    bool flip = a > b;
    std::uint64_t k = key(flip ? b : a, flip ? a : b);
    std::size_t h = slot(k);
    if (keys_[h] != k) return false;
    for (int d = 0; d < Dim; ++d) shear[d] = (flip && d < Odd) ? -values_[h * Dim + d] : values_[h * Dim + d];
    return true;
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  // ids are below 2^31; the wall is id -1 -> 2^31 - 1 after the offset.
  static std::uint64_t key(std::int64_t a, std::int64_t b) {
    return (static_cast<std::uint64_t>(a + 1) << 32) | static_cast<std::uint64_t>(b + 1);
  }
  std::size_t slot(std::uint64_t k) const {
    std::uint64_t h = k * 0x9E3779B97F4A7C15ull;
    std::size_t i = static_cast<std::size_t>(h >> 20) & mask_;
    while (keys_[i] != kEmpty && keys_[i] != k) i = (i + 1) & mask_;
    return i;
  }
  std::vector<std::uint64_t> keys_;
  std::vector<double> values_;
  std::size_t mask_ = 0;
};

}  // namespace crater
