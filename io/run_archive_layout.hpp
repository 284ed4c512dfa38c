#pragma once
// Names in run.h5 shared by its writer and reader (docs/output.md describes the layout).
#include <cstdint>
#include <cstdio>
#include <string>

namespace crater::run_archive {

inline constexpr const char* kFormat = "crater run archive";
inline constexpr std::int64_t kFormatVersion = 1;
inline constexpr const char* kFramesGroup = "frames";
// Set last on a frame group: a frame without it was being written when the run stopped.
inline constexpr const char* kCompleteAttribute = "complete";

inline std::string frame_group_name(std::size_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", frame);
  return name;
}

}  // namespace crater::run_archive
