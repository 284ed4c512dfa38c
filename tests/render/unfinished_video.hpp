#pragma once
// Whether a video's unfinished file (render/ffmpeg_video_writer.hpp unfinished_path:
// PATH.part or PATH.PID-K.part) is left beside it: a failed or abandoned video leaves none.
#include <filesystem>
#include <string>

namespace crater::test {

inline bool unfinished_video_left(const std::filesystem::path& video) {
  std::error_code ec;
  const std::string prefix = video.filename().string() + ".";
  for (const auto& e : std::filesystem::directory_iterator(video.parent_path(), ec))
    if (e.path().extension() == ".part" && e.path().filename().string().rfind(prefix, 0) == 0) return true;
  return false;
}

}  // namespace crater::test
