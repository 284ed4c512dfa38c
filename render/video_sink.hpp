#pragma once
// In-situ rendering: a SnapshotSink that renders each frame it is given as the run goes
// and streams it into an MP4 (FfmpegVideoWriter). The engine calls begin(), write() every
// interval() steps, end().
#include <cstdint>
#include <memory>
#include <string>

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

  std::int64_t frames() const { return writer_ ? writer_->frames() : 0; }
  const std::string& output_path() const { return resolved_path_; }

 private:
  RenderOptions options_;
  std::string path_, resolved_path_;
  std::int64_t interval_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<FfmpegVideoWriter> writer_;
};

// RenderOptions for one [[video]] table of a scene (view, size, fps, magnify, quantity,
// threshold, camera); throws InputError naming the key.
RenderOptions render_options_from(const VideoSpec& spec);

}  // namespace crater
