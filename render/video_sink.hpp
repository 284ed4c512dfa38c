#pragma once
// In-situ rendering: a SnapshotSink that renders each frame it is given as the run goes
// and streams it into an MP4 (FfmpegVideoWriter). The engine calls begin(), write() every
// interval() steps, end().
//
// So that a resumed run continues its video, the frames between two of the run's
// checkpoints go into one segment, PATH.segments/NNNN.mp4, finished at the checkpoint
// (with PATH.segments/state.txt: the framing fixed at the first frame, which the resumed
// run's renderer adopts, and the segments' frame counts);
// end() joins the segments into PATH (frames copied, not encoded again: mp4_concat.hpp),
// and after a finished run drop_resume_files() removes them. A resumed run drops the
// segments after its checkpoint and PATH, and encodes the rest of the video as new
// segments: the video is continued, every frame of it rendered once.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/ffmpeg_video_writer.hpp"
#include "render/frame_renderer.hpp"
#include "render/render_options.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

class VideoSink final : public SnapshotSink {
 public:
  // path: absolute, or relative to RUN_DIR/videos/ (created at begin()). options are
  // validated here (InputError).
  VideoSink(const RenderOptions& options, std::string path, std::int64_t interval);
  // From a scene's [[video]] table.
  static std::unique_ptr<VideoSink> from_spec(const VideoSpec& spec);

  SnapshotFields fields() const override;
  std::int64_t interval() const override { return interval_; }
  void begin(const RunInfo& info) override;
  void write(const Snapshot& frame) override;
  void end() override;  // throws std::runtime_error if ffmpeg failed
  std::int64_t checkpoint() override;  // finishes the segment; returns the number of whole segments
  void resume(const RunInfo& info, const ResumePoint& at) override;
  void drop_resume_files() override;

  std::int64_t frames() const { return frames_; }  // written by this sink (since begin() or resume())
  const std::string& output_path() const { return resolved_path_; }

 private:
  RenderOptions options_;
  std::string path_, resolved_path_;
  std::int64_t interval_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<FfmpegVideoWriter> writer_;  // the segment being written, if any
  std::vector<std::int64_t> segment_frames_;    // frames of each whole segment
  std::int64_t frames_ = 0;

  void prepare(const RunInfo& info);            // resolved_path_ and the renderer
  std::string segment_directory() const { return resolved_path_ + ".segments"; }
  std::string segment_path(std::size_t k) const;
  void close_segment();
};

// RenderOptions for one [[video]] table of a scene (view, size, fps, magnify, quantity,
// threshold, camera); throws InputError naming the key.
RenderOptions render_options_from(const VideoSpec& spec);

}  // namespace crater
