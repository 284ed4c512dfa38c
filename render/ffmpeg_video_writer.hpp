#pragma once
// MP4 (H.264, yuv420p) from rgb24 frames, through the `ffmpeg` program: frames go to its
// stdin as rawvideo, its stderr goes to a temporary file that is quoted in the error if
// it fails. close() waits for it and throws unless it exited with status 0.
// SIGPIPE is ignored process-wide once a writer opens, so a dead ffmpeg shows up as a
// write error (EPIPE) with its message, not as the death of the caller.
#include <cstdint>
#include <string>
#include <vector>

namespace crater {

// In-situ video (`crater run`): ffmpeg encodes while the simulation's threads run, and at
// equal priority it takes a core from one of them, which the other then waits for at the
// step's barriers; niced, it encodes in the time the simulation leaves (the 2D reference
// impact with a 1080p frame every 100 steps, 1400 steps: 1.69 -> 1.60 s and 1.84 -> 1.77 s,
// medians of 5 in two sets; docs/rendering.md).
inline constexpr int kInSituEncoderNice = 19;

// The name a video (or a join of segments) is written under until it is finished:
// PATH.PID-K.part, K counting the writers of this process. One name per writer, because an
// encoder outlives a run killed by SIGKILL (it is out of crater's process group, and finishes
// the frames it was sent), and the run resumed at once writes the same segment again: under
// one shared name the two ffmpeg processes wrote into one file.
std::string unfinished_path(const std::string& path);

class FfmpegVideoWriter {
 public:
  // width, height even (H.264 yuv420p); fps >= 1. Throws std::runtime_error if ffmpeg
  // cannot be started.
  // preset: an x264 preset (is_x264_preset). nice: the encoder's scheduling niceness
  // (0-19, added to the caller's); in-situ video passes kInSituEncoderNice.
  FfmpegVideoWriter(const std::string& path, int width, int height, int fps, const std::string& preset, int nice = 0);
  // ffmpeg writes unfinished_path(PATH); close() renames it to PATH once ffmpeg has
  // finished it. The destructor of a writer not closed (an exception on the way) removes it.
  ~FfmpegVideoWriter();
  FfmpegVideoWriter(const FfmpegVideoWriter&) = delete;
  FfmpegVideoWriter& operator=(const FfmpegVideoWriter&) = delete;

  // One frame, width*height*3 bytes, top row first.
  void write(const std::vector<std::uint8_t>& rgb);
  // Finishes the file; throws std::runtime_error with ffmpeg's stderr if it failed.
  void close();
  std::int64_t frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string stderr_tail() const;
  int end_input_and_wait();  // closes ffmpeg's stdin, waits for it to exit; its wait status
  std::string path_, part_path_;
  int width_, height_;
  int stdin_fd_ = -1;
  int pid_ = -1;
  std::string stderr_path_;
  std::int64_t frames_ = 0;
};

}  // namespace crater
