#pragma once
// Sums over the grains whose order of additions is fixed by the grain count alone, so that
// the result is bitwise the same on any number of threads. OpenMP's `reduction(+)` adds
// one partial sum per thread, over that thread's share, in the order the threads arrive:
// the bits then depend on the thread count (and, from three threads on, on the run). Here
// the grains go in blocks of kFixedSumBlock, each block summed in grain order by whichever
// thread takes it, and the blocks' sums are then added in block order on one thread.
#include <array>
#include <cstddef>
#include <vector>

namespace crater {

inline constexpr std::size_t kFixedSumBlock = 256;

// K running sums over grains [0, n): add_terms(i, s) adds grain i's terms into s[0..K).
// `scratch` holds the blocks' sums between calls (no allocation per step once sized).
template <int K, class AddTerms>
std::array<double, K> fixed_order_sum(std::size_t n, bool parallel, std::vector<double>& scratch, AddTerms&& add_terms) {
  const std::size_t blocks = (n + kFixedSumBlock - 1) / kFixedSumBlock;
  scratch.resize(blocks * K);  // every block writes its own sums below
  double* partial = scratch.data();
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t b = 0; b < blocks; ++b) {
    double s[K] = {};
    const std::size_t end = (b + 1) * kFixedSumBlock < n ? (b + 1) * kFixedSumBlock : n;
    for (std::size_t i = b * kFixedSumBlock; i < end; ++i) add_terms(i, s);
    for (int k = 0; k < K; ++k) partial[b * K + k] = s[k];
  }
  std::array<double, K> total{};
  for (std::size_t b = 0; b < blocks; ++b)
    for (int k = 0; k < K; ++k) total[k] += partial[b * K + k];
  return total;
}

}  // namespace crater
