#pragma once
// Reading a plot back to check it: size, and how many pixels carry a given colour.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace crater::test {

struct PngImage {
  int width = 0, height = 0, components = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
  bool valid = false;
  // Pixels within tolerance (per channel) of colour.
  std::size_t count(const std::array<std::uint8_t, 3>& colour, int tolerance = 24) const;
  std::size_t distinct_colours() const;
};

// Reads with VTK's PNG reader; valid is false if the file is not a PNG.
PngImage read_png(const std::string& path);

}  // namespace crater::test
