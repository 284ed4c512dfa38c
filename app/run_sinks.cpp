#include "app/run_sinks.hpp"

#include "io/output_sinks.hpp"
#include "render/video_sink.hpp"

namespace crater {

std::vector<std::unique_ptr<SnapshotSink>> scene_sinks(const Scene& scene) {
  std::vector<std::unique_ptr<SnapshotSink>> sinks = make_output_sinks(scene.output);
  for (const VideoSpec& v : scene.videos) sinks.push_back(VideoSink::from_spec(v));
  return sinks;
}

}  // namespace crater
