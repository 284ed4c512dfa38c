#include "render/video_sink.hpp"

#include <filesystem>

#include "render/frame_labels.hpp"
#include "sim/scene.hpp"

namespace crater {

RenderOptions render_options_from(const VideoSpec& spec) {
  RenderOptions o;
  o.views = {parse_view_kind(spec.view, "[[video]] view")};
  o.width = spec.width;
  o.height = spec.height;
  o.fps = spec.fps;
  o.preset = spec.preset;
  o.magnify = spec.magnify;
  o.quantity = spec.quantity;
  o.threshold = spec.threshold;
  if (spec.camera == "bed") o.camera = CameraMode::bed;
  else if (spec.camera == "follow") o.camera = CameraMode::follow;
  else throw InputError("[[video]] camera: unknown camera '" + spec.camera + "'; allowed: bed, follow");
  o.validate();
  return o;
}

VideoSink::VideoSink(const RenderOptions& options, std::string path, std::int64_t interval)
    : options_(options), path_(std::move(path)), interval_(interval) {
  options_.validate();
  if (interval_ < 1) throw InputError("[[video]] interval: must be >= 1 step");
}

std::unique_ptr<VideoSink> VideoSink::from_spec(const VideoSpec& spec) {
  const std::string file = spec.file.empty() ? spec.view + ".mp4" : spec.file;
  return std::make_unique<VideoSink>(render_options_from(spec), file, spec.interval);
}

SnapshotFields VideoSink::fields() const {
  SnapshotFields f;
  for (ViewKind v : options_.views) f |= view_fields(v, options_.quantity);
  return f;
}

void VideoSink::begin(const RunInfo& info) {
  namespace fs = std::filesystem;
  fs::path out(path_);
  if (out.is_relative() && !info.run_dir.empty()) out = fs::path(info.run_dir) / "videos" / out;
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  resolved_path_ = out.string();
  const std::string name = info.scene ? info.scene->name : std::string();
  renderer_ = std::make_unique<FrameRenderer>(options_, labels_from(name, info.derived));
  writer_ = std::make_unique<FfmpegVideoWriter>(resolved_path_, options_.width, options_.height, options_.fps, options_.preset,
                                                kInSituEncoderNice);
}

void VideoSink::write(const Snapshot& frame) {
  if (!renderer_) begin(RunInfo{});
  renderer_->render(frame);
  writer_->write(renderer_->rgb());
}

void VideoSink::end() {
  if (writer_) writer_->close();
}

}  // namespace crater
