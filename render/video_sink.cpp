#include "render/video_sink.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "render/frame_labels.hpp"
#include "render/mp4_concat.hpp"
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

namespace {

// PATH.segments/state.txt, rewritten at every checkpoint: the renderer's framing fixed at
// the first frame, and the frame count of each whole segment (full-precision numbers).
struct SegmentState {
  FirstFrameFraming framing;
  std::vector<std::int64_t> frames;  // per whole segment
};

void write_state(const std::string& path, const SegmentState& st) {
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::trunc);
    const FirstFrameFraming& f = st.framing;
    char line[256];
    std::snprintf(line, sizeof line, "dimension %d\nregion %.17g %.17g %.17g %.17g\n", f.dimension, f.region[0], f.region[1],
                  f.region[2], f.region[3]);
    out << line;
    for (const auto& v : f.views) {
      std::snprintf(line, sizeof line, "view %.17g %.17g %.17g %.17g %.17g\n", v[0], v[1], v[2], v[3], v[4]);
      out << line;
    }
    for (std::int64_t n : st.frames) out << "segment " << n << "\n";
    if (!out.flush()) throw std::runtime_error("video: cannot write " + part);
  }
  std::filesystem::rename(part, path);
}

SegmentState read_state(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": missing; the stopped run's video framing and segments are in it (run the scene again)");
  SegmentState st;
  FirstFrameFraming& f = st.framing;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::istringstream words(line);
    std::string key;
    words >> key;
    bool ok = true;
    if (key == "dimension") ok = static_cast<bool>(words >> f.dimension) && (f.dimension == 2 || f.dimension == 3);
    else if (key == "region") ok = static_cast<bool>(words >> f.region[0] >> f.region[1] >> f.region[2] >> f.region[3]);
    else if (key == "view") {
      std::array<double, 5> v{};
      ok = static_cast<bool>(words >> v[0] >> v[1] >> v[2] >> v[3] >> v[4]);
      f.views.push_back(v);
    } else if (key == "segment") {
      std::int64_t n = 0;
      ok = static_cast<bool>(words >> n) && n > 0;
      st.frames.push_back(n);
    } else ok = false;
    if (!ok) throw InputError(path + ": line " + std::to_string(number) + ": not a line of a video's segment state");
  }
  if (f.dimension == 0) throw InputError(path + ": no dimension line");
  return st;
}

}  // namespace

void VideoSink::prepare(const RunInfo& info) {
  namespace fs = std::filesystem;
  fs::path out(path_);
  if (out.is_relative() && !info.run_dir.empty()) out = fs::path(info.run_dir) / "videos" / out;
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  resolved_path_ = out.string();
  const std::string name = info.scene ? info.scene->name : std::string();
  renderer_ = std::make_unique<FrameRenderer>(options_, labels_from(name, info.derived));
}

void VideoSink::begin(const RunInfo& info) {
  prepare(info);
  std::error_code ec;
  std::filesystem::remove_all(segment_directory(), ec);  // of an earlier run into the same file
  segment_frames_.clear();
}

std::string VideoSink::segment_path(std::size_t k) const {
  char name[32];
  std::snprintf(name, sizeof name, "%04zu.mp4", k);
  return (std::filesystem::path(segment_directory()) / name).string();
}

void VideoSink::write(const Snapshot& frame) {
  if (!renderer_) begin(RunInfo{});
  if (!writer_) {
    std::filesystem::create_directories(segment_directory());
    writer_ = std::make_unique<FfmpegVideoWriter>(segment_path(segment_frames_.size()), options_.width, options_.height,
                                                  options_.fps, options_.preset, kInSituEncoderNice);
  }
  renderer_->render(frame);
  writer_->write(renderer_->rgb());
  ++frames_;
}

void VideoSink::close_segment() {
  if (!writer_) return;
  std::unique_ptr<FfmpegVideoWriter> writer = std::move(writer_);
  writer->close();
  segment_frames_.push_back(writer->frames());
}

std::int64_t VideoSink::checkpoint() {
  close_segment();
  if (!segment_frames_.empty()) write_state(segment_directory() + "/state.txt", {renderer_->framing(), segment_frames_});
  return static_cast<std::int64_t>(segment_frames_.size());
}

void VideoSink::end() {
  close_segment();
  if (segment_frames_.empty()) return;  // no frame rendered
  std::vector<Mp4Part> parts;
  for (std::size_t k = 0; k < segment_frames_.size(); ++k)
    parts.push_back({segment_path(k), static_cast<double>(segment_frames_[k]) / options_.fps});
  if (parts.size() > 1) {
    concatenate_mp4(parts, resolved_path_);
    return;
  }
  // one segment is the video: linked under its name (a copy where links are not allowed)
  namespace fs = std::filesystem;
  const std::string part = resolved_path_ + ".part";
  std::error_code ec;
  fs::remove(part, ec);
  fs::create_hard_link(parts[0].path, part, ec);
  if (ec) fs::copy_file(parts[0].path, part, fs::copy_options::overwrite_existing);
  fs::rename(part, resolved_path_);
}

void VideoSink::drop_resume_files() {
  std::error_code ec;
  if (!resolved_path_.empty()) std::filesystem::remove_all(segment_directory(), ec);
}

void VideoSink::resume(const RunInfo& info, const ResumePoint& at) {
  namespace fs = std::filesystem;
  prepare(info);
  segment_frames_.clear();
  const auto kept = static_cast<std::size_t>(at.mark);
  std::error_code ec;
  // the video a stop joined (or was joining) goes: it is joined again at the end
  fs::remove(resolved_path_, ec);
  std::vector<fs::path> later;
  // its unfinished files (PATH.part of end()'s link, unfinished_path's of a join)
  const std::string joining = fs::path(resolved_path_).filename().string() + ".";
  for (const auto& e : fs::directory_iterator(fs::path(resolved_path_).parent_path(), ec))
    if (e.path().extension() == ".part" && e.path().filename().string().rfind(joining, 0) == 0) later.push_back(e.path());
  for (const auto& e : fs::directory_iterator(segment_directory(), ec)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".part") later.push_back(e.path());
    else if (e.path().extension() == ".mp4" && std::strtoull(name.c_str(), nullptr, 10) >= kept) later.push_back(e.path());
  }
  for (const auto& p : later) fs::remove(p, ec);
  if (kept == 0) return;
  SegmentState st = read_state(segment_directory() + "/state.txt");
  if (st.frames.size() < kept)
    throw InputError(segment_directory() + "/state.txt: lists " + std::to_string(st.frames.size()) +
                     " segments, the checkpoint follows " + std::to_string(kept));
  st.frames.resize(kept);
  for (std::size_t k = 0; k < kept; ++k)
    if (!fs::is_regular_file(segment_path(k), ec))
      throw InputError(segment_path(k) + ": missing; the video's frames before the checkpoint are in it (run the scene again)");
  renderer_->adopt(st.framing);
  segment_frames_ = std::move(st.frames);
}

}  // namespace crater
