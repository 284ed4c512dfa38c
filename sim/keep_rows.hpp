#pragma once
// Rows of a flat array (`stride` values each) kept by a mask: row k stays where keep[k] is
// set, and every row past the mask's end stays (the intruder after a rank's grains). An
// array that does not hold `rows` rows (a field not asked for) is left as it is.
#include <cstdint>
#include <vector>

namespace crater {

template <class T>
void keep_rows(std::vector<T>& v, std::size_t stride, std::size_t rows, const std::vector<std::uint8_t>& keep) {
  if (v.size() != rows * stride) return;
  std::size_t at = 0;
  for (std::size_t k = 0; k < rows; ++k)
    if (k >= keep.size() || keep[k])
      for (std::size_t c = 0; c < stride; ++c) v[at++] = v[k * stride + c];
  v.resize(at);
}

}  // namespace crater
