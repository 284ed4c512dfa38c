// The demo run's videos, end to end with DISPLAY unset: `crater run` of the demo scene
// (shortened to 0.03 s after the launch, frames made small) renders its [[video]] tables
// in situ, and `crater render` draws the run's run.h5 afterwards; ffprobe reads every mp4
// as H.264, yuv420p, of the asked size, with one frame per interval.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/read_text.hpp"
#include "tests/render/ffprobe.hpp"

namespace fs = std::filesystem;

namespace {

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

void expect_video(const fs::path& p, int width, int height, long frames) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const auto f = crater::test::ffprobe(p.string());
  EXPECT_EQ(f.count("codec_name") ? f.at("codec_name") : "", "h264") << p;
  EXPECT_EQ(f.count("pix_fmt") ? f.at("pix_fmt") : "", "yuv420p") << p;
  EXPECT_EQ(f.count("width") ? f.at("width") : "", std::to_string(width)) << p;
  EXPECT_EQ(f.count("height") ? f.at("height") : "", std::to_string(height)) << p;
  EXPECT_EQ(f.count("nb_read_frames") ? f.at("nb_read_frames") : "", std::to_string(frames)) << p;
}
}  // namespace

TEST(DemoVideos, InSituAndOfflineMp4sAreH264WithEveryFrame) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display == nullptr || *display == '\0') << "the test must run without DISPLAY";
  const fs::path dir = fs::temp_directory_path() / "crater_demo_video_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "scenes/demo_2d_1000.toml");
  replace_all(scene, "max_time = 0.5", "max_time = 0.03");
  replace_all(scene, "width = 1280", "width = 320");
  replace_all(scene, "height = 720", "height = 180");
  replace_all(scene, "vtu_interval = 500", "vtu_interval = 0");
  std::ofstream(dir / "demo_short.toml") << scene;
  const std::string run = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " run '" +
                          (dir / "demo_short.toml").string() + "' -o '" + (dir / "run").string() + "' -q > '" +
                          (dir / "run.txt").string() + "' 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(run.c_str())), 0) << crater::test::read_text(dir / "run.txt");
  std::smatch m;
  const std::string log = crater::test::read_text(dir / "run" / "log.txt");
  ASSERT_TRUE(std::regex_search(log, m, std::regex("summary: .* (\\d+) steps in"))) << log;
  const long steps = std::stol(m[1]);
  // in situ: one frame at the launch and one every 25 steps
  expect_video(dir / "run" / "videos" / "force-chains.mp4", 320, 180, steps / 25 + 1);
  expect_video(dir / "run" / "videos" / "displacement.mp4", 320, 180, steps / 25 + 1);
  // offline, from run.h5 (a frame every 250 steps)
  const std::string render = std::string(CRATER_BINARY) + " render '" + (dir / "run").string() +
                             "' --view force-chains --size 640x360 -o '" + (dir / "offline.mp4").string() + "' > '" +
                             (dir / "render.txt").string() + "' 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(render.c_str())), 0) << crater::test::read_text(dir / "render.txt");
  expect_video(dir / "offline.mp4", 640, 360, steps / 250 + 1);
  // every second archived frame: half the frames (the first one kept)
  const std::string every = std::string(CRATER_BINARY) + " render '" + (dir / "run").string() +
                            "' --view velocity --size 320x180 --every 2 -o '" + (dir / "every2.mp4").string() + "' > '" +
                            (dir / "every.txt").string() + "' 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(every.c_str())), 0) << crater::test::read_text(dir / "every.txt");
  expect_video(dir / "every2.mp4", 320, 180, (steps / 250 + 1 + 1) / 2);
  // the study's set beside the in-situ videos, which it must leave as they are
  const std::string supplemental = std::string(CRATER_BINARY) + " render '" + (dir / "run").string() +
                                   "' --supplemental '" + (dir / "run").string() + "' --size 256x144 > '" +
                                   (dir / "supplemental.txt").string() + "' 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(supplemental.c_str())), 0) << crater::test::read_text(dir / "supplemental.txt");
  for (const char* name : {"pulse-propagation", "force-chains", "displacement-bottom-x40", "velocity-field"})
    expect_video(dir / "run" / "videos" / "supplemental" / (std::string(name) + ".mp4"), 256, 144, steps / 250 + 1);
  expect_video(dir / "run" / "videos" / "force-chains.mp4", 320, 180, steps / 25 + 1);
}
