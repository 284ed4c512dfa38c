// VideoSink writes an MP4 that ffprobe reads as H.264, yuv420p, N frames, the asked size.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "ffprobe.hpp"
#include "pixel_probe.hpp"
#include "unfinished_video.hpp"
#include "render/video_sink.hpp"
#include "sim/scene.hpp"

using namespace crater;
using namespace crater::test;

TEST(VideoSink, WritesH264Yuv420pWithEveryFrame) {
  const auto dir = std::filesystem::temp_directory_path() / ("crater-video-test-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  RenderOptions o;
  o.views = {ViewKind::force_chains, ViewKind::velocity};
  o.width = 320;
  o.height = 240;
  o.fps = 10;
  o.preset = "ultrafast";  // the in-situ speed choice still writes H.264 yuv420p
  VideoSink sink(o, "test.mp4", 1);
  EXPECT_TRUE(sink.fields().contacts);
  EXPECT_TRUE(sink.fields().velocities);
  RunInfo info;
  info.run_dir = dir.string();
  sink.begin(info);
  const int frames = 12;
  Snapshot s = empty_2d(10, 10);
  const auto a = add_grain(s, 4, 5, 0.5), b = add_grain(s, 5, 5, 0.5);
  add_contact(s, a, b, 1.0);
  for (int k = 0; k < frames; ++k) {
    s.time = k * 1e-4;
    s.position[3 * a + 1] = 5 + 0.1 * k;
    s.velocity[3 * a + 1] = 0.1 * k;
    sink.write(s);
  }
  sink.end();
  EXPECT_EQ(sink.frames(), frames);
  const std::string path = (dir / "videos" / "test.mp4").string();
  ASSERT_EQ(sink.output_path(), path);
  ASSERT_TRUE(std::filesystem::exists(path));
  const auto info_fields = ffprobe(path);
  EXPECT_EQ(info_fields.at("codec_name"), "h264");
  EXPECT_EQ(info_fields.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(info_fields.at("width"), "320");
  EXPECT_EQ(info_fields.at("height"), "240");
  EXPECT_EQ(info_fields.at("nb_read_frames"), std::to_string(frames));
  std::filesystem::remove_all(dir);
}

TEST(FfmpegVideoWriter, ReportsFfmpegFailureWithItsMessage) {
  // A directory that does not exist: ffmpeg fails to open the output, close() says why.
  FfmpegVideoWriter writer("/nonexistent-dir-crater/x.mp4", 64, 64, 10, kDefaultX264Preset);
  std::vector<std::uint8_t> frame(64 * 64 * 3, 0);
  try {
    for (int k = 0; k < 200; ++k) writer.write(frame);
    writer.close();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nonexistent-dir-crater"), std::string::npos) << e.what();
  }
}

TEST(FfmpegVideoWriter, OnlyAFinishedVideoGetsItsName) {
  const auto dir = std::filesystem::temp_directory_path() / ("crater-video-part-test-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::vector<std::uint8_t> frame(64 * 64 * 3, 128);
  const auto done = dir / "done.mp4", abandoned = dir / "abandoned.mp4";
  {
    FfmpegVideoWriter writer(done.string(), 64, 64, 10, "ultrafast");
    for (int k = 0; k < 3; ++k) writer.write(frame);
    EXPECT_FALSE(std::filesystem::exists(done)) << "named before it was finished";
    writer.close();
  }
  EXPECT_TRUE(std::filesystem::exists(done));
  EXPECT_EQ(ffprobe(done.string()).at("nb_read_frames"), "3");
  {
    // an exception on its way: the writer is destroyed without close()
    FfmpegVideoWriter writer(abandoned.string(), 64, 64, 10, "ultrafast");
    for (int k = 0; k < 3; ++k) writer.write(frame);
  }
  EXPECT_FALSE(std::filesystem::exists(abandoned));
  EXPECT_FALSE(crater::test::unfinished_video_left(abandoned));
  EXPECT_FALSE(crater::test::unfinished_video_left(done));
  std::filesystem::remove_all(dir);
}

// The encoder of a run killed by SIGKILL finishes its frames after the run is gone, while
// the run resumed at once writes the same segment again: two writers of one video at a
// time must not write into one file (under one shared PATH.part the later one's open
// truncated what the first had written, and the resumed video lost its frames).
TEST(FfmpegVideoWriter, TwoWritersOfOneVideoDoNotShareAFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("crater-video-two-writers-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto video = dir / "0001.mp4";
  const std::vector<std::uint8_t> frame(64 * 64 * 3, 200);
  {
    FfmpegVideoWriter kept(video.string(), 64, 64, 10, "ultrafast");
    for (int k = 0; k < 5; ++k) kept.write(frame);
    {
      // the killed run's encoder: started after, abandoned without close()
      FfmpegVideoWriter orphan(video.string(), 64, 64, 10, "ultrafast");
      for (int k = 0; k < 2; ++k) orphan.write(frame);
      kept.close();
    }
  }
  ASSERT_TRUE(std::filesystem::exists(video));
  EXPECT_EQ(ffprobe(video.string()).at("nb_read_frames"), "5");
  EXPECT_FALSE(crater::test::unfinished_video_left(video));
  std::filesystem::remove_all(dir);
}

TEST(VideoSink, FromASceneVideoTable) {
  std::ifstream in(CRATER_SOURCE_DIR "/scenes/demo_2d_1000.toml");
  std::stringstream text;
  text << in.rdbuf()
       << "\n[[video]]\nview = \"displacement\"\nfile = \"d.mp4\"\ninterval = 50\nwidth = 640\nheight = 360\n"
          "magnify = 20\ncamera = \"follow\"\n";
  const Scene scene = parse_scene(text.str(), "demo+video.toml");
  ASSERT_GE(scene.videos.size(), 1u);
  const VideoSpec& added = scene.videos.back();  // after the demo's own videos
  const auto sink = VideoSink::from_spec(added);
  EXPECT_EQ(sink->interval(), 50);
  EXPECT_TRUE(sink->fields().displacements);
  EXPECT_FALSE(sink->fields().contacts);
  const RenderOptions o = render_options_from(added);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.magnify, 20.0);
  EXPECT_EQ(o.camera, CameraMode::follow);
}
