#pragma once
// A frame (rgb24, top row first) as a PNG file. Throws std::runtime_error naming the file.
#include <cstdint>
#include <string>
#include <vector>

namespace crater {

void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace crater
