#pragma once
// Joins MP4 files of one encoding (same codec, size and frame rate: the segments a
// VideoSink writes between a run's checkpoints) into one, through `ffmpeg -f concat -c
// copy`: the frames are copied, not encoded again. Written as PATH.part and renamed, so a
// file with the final name is always whole.
#include <string>
#include <vector>

namespace crater {

// A part and its duration (s): its frames / fps. Given to ffmpeg, it places the next part's
// frames exactly (from the file, B-frame reordering shifts them by a fraction of a frame).
struct Mp4Part {
  std::string path;
  double seconds = 0;
};

// Throws std::runtime_error with ffmpeg's message if it fails (nothing is left at PATH then).
void concatenate_mp4(const std::vector<Mp4Part>& parts, const std::string& path);

}  // namespace crater
