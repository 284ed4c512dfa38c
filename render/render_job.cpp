#include "render/render_job.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "render/ffmpeg_video_writer.hpp"
#include "render/frame_renderer.hpp"
#include "render/png_still.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"

namespace crater {

FrameLabels labels_for_source(const SnapshotSource& source, const std::string& fallback_title) {
  // V0/V_a and B as the run used them: an archive's own derived parameters over those of
  // its scene text (the archives of sweeps by older crater binaries hold the sweep's scene,
  // not the run's speed)
  std::optional<DerivedParameters> derived;
  if (source.has_derived()) {
    try {
      derived = source.derived();
    } catch (const std::exception&) {
    }
  }
  std::string title = fallback_title;
  const std::string text = source.scene_text();
  if (!text.empty()) {
    try {
      const Scene scene = parse_scene(text, "scene in " + fallback_title);
      if (!scene.name.empty()) title = scene.name;
      if (!derived) derived = derive_parameters(scene);
    } catch (const std::exception&) {
      // Not a scene we can parse (other version, other tool): the title alone is still right.
    }
  }
  return labels_from(title, derived ? &*derived : nullptr);
}

std::size_t run_render_job(const SnapshotSource& source, const RenderJob& job, const FrameProgress& progress) {
  const std::size_t total = source.frame_count();
  // A view whose field the input lacks would draw an empty picture: say so, before any frame.
  for (ViewKind v : job.options.views)
    if (const std::string why = source.missing(view_fields(v, job.options.quantity)); !why.empty())
      throw InputError(job.input + ": --view " + view_kind_name(v) + " needs " + why);
  // The command line checked that this directory can be made and written.
  const std::filesystem::path parent = std::filesystem::path(job.output).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  FrameLabels labels = labels_for_source(source, job.label);
  if (!job.options.title.empty()) labels.title = job.options.title;
  FrameRenderer renderer(job.options, labels);
  if (job.still >= 0) {
    const auto frame = static_cast<std::size_t>(job.still);
    if (frame >= total)
      throw InputError("--still: frame " + std::to_string(job.still) + " does not exist; " + job.input + " has " +
                       std::to_string(total) + " frames (0.." + std::to_string(total ? total - 1 : 0) + ")");
    renderer.render(source.read(frame));
    write_png(job.output, renderer.rgb(), renderer.width(), renderer.height());
    if (progress) progress(1, 1);
    return 1;
  }
  if (total == 0) throw InputError(job.input + ": has no frames to render");
  const auto every = static_cast<std::size_t>(std::max<std::int64_t>(1, job.every));
  const std::size_t frames = (total + every - 1) / every;
  FfmpegVideoWriter writer(job.output, job.options.width, job.options.height, job.options.fps, job.options.preset);
  for (std::size_t k = 0; k < frames; ++k) {
    renderer.render(source.read(k * every));
    writer.write(renderer.rgb());
    if (progress) progress(k + 1, frames);
  }
  writer.close();
  return frames;
}

}  // namespace crater
