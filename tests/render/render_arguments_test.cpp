// `crater render` options are checked before any work: one InputError naming the option
// and what is allowed (main maps it to exit status 2).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "app/render_arguments.hpp"
#include "sim/scene.hpp"

using namespace crater;
namespace fs = std::filesystem;

namespace {

class RenderArguments : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("crater-render-args-" + std::to_string(getpid()));
    fs::remove_all(root_);
    for (const char* run : {"sweep/v0.05", "sweep/v0.10"}) {
      fs::create_directories(root_ / run);
      std::ofstream(root_ / run / "run.h5") << "";
    }
    run_ = (root_ / "sweep/v0.05").string();
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string error_of(std::vector<std::string> args) {
    try {
      parse_render_arguments(args);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path root_;
  std::string run_;
};

}  // namespace

TEST_F(RenderArguments, WrongViewNamesOptionAndAllowedViews) {
  const auto m = error_of({run_, "--view", "chains", "-o", (root_ / "a.mp4").string()});
  EXPECT_NE(m.find("--view"), std::string::npos) << m;
  EXPECT_NE(m.find("force-chains"), std::string::npos) << m;
}

TEST_F(RenderArguments, OddFrameSizeIsRefused) {
  const auto m = error_of({run_, "--size", "1919x1080", "-o", (root_ / "a.mp4").string()});
  EXPECT_NE(m.find("--size"), std::string::npos) << m;
  EXPECT_NE(m.find("even"), std::string::npos) << m;
}

TEST_F(RenderArguments, EveryKthFrameIsAPositiveCountForVideosOnly) {
  EXPECT_EQ(parse_render_arguments({run_, "--every", "3", "-o", (root_ / "a.mp4").string()}).jobs.at(0).every, 3);
  EXPECT_EQ(parse_render_arguments({run_, "-o", (root_ / "a.mp4").string()}).jobs.at(0).every, 1);
  EXPECT_NE(error_of({run_, "--every", "0", "-o", (root_ / "a.mp4").string()}).find("--every: must be >= 1"), std::string::npos);
  EXPECT_NE(error_of({run_, "--every", "2", "--still", "1", "-o", (root_ / "a.png").string()}).find("--every: not with --still"),
            std::string::npos);
}

TEST_F(RenderArguments, UnknownPresetNamesOptionAndAllowedPresets) {
  const auto m = error_of({run_, "--preset", "quick", "-o", (root_ / "a.mp4").string()});
  EXPECT_NE(m.find("--preset"), std::string::npos) << m;
  EXPECT_NE(m.find("ultrafast"), std::string::npos) << m;
  EXPECT_EQ(parse_render_arguments({run_, "--preset", "ultrafast", "-o", (root_ / "a.mp4").string()}).jobs.at(0).options.preset,
            "ultrafast");
}

TEST_F(RenderArguments, UnwritableOutputIsRefused) {
  fs::create_directories(root_ / "locked");
  fs::permissions(root_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  if (access((root_ / "locked").c_str(), W_OK) == 0) GTEST_SKIP() << "running as root: permissions not enforced";
  const auto m = error_of({run_, "-o", (root_ / "locked/a.mp4").string()});
  EXPECT_NE(m.find("-o"), std::string::npos) << m;
  EXPECT_NE(m.find("not writable"), std::string::npos) << m;
  fs::permissions(root_ / "locked", fs::perms::owner_all);
}

TEST_F(RenderArguments, UnwritableSystemDirectoryIsRefusedEvenForRoot) {
  // Nobody can create files in /proc.
  const auto m = error_of({run_, "-o", "/proc/crater.mp4"});
  EXPECT_NE(m.find("-o"), std::string::npos) << m;
  EXPECT_NE(m.find("not writable"), std::string::npos) << m;
  const auto s = error_of({run_, "--supplemental", "/proc"});
  EXPECT_NE(s.find("--supplemental"), std::string::npos) << s;
}

TEST_F(RenderArguments, OutputUnderAFileIsRefused) {
  std::ofstream(root_ / "plain") << "x";
  const auto m = error_of({run_, "-o", (root_ / "plain/a.mp4").string()});
  EXPECT_NE(m.find("-o"), std::string::npos) << m;
  EXPECT_NE(m.find("not a directory"), std::string::npos) << m;
}

TEST_F(RenderArguments, WrongExtensionAndMissingInput) {
  EXPECT_NE(error_of({run_, "-o", (root_ / "a.avi").string()}).find(".mp4"), std::string::npos);
  EXPECT_NE(error_of({run_, "--still", "3", "-o", (root_ / "a.mp4").string()}).find(".png"), std::string::npos);
  EXPECT_NE(error_of({(root_ / "nope").string(), "-o", (root_ / "a.mp4").string()}).find("no such"), std::string::npos);
  EXPECT_NE(error_of({run_, "--bogus"}).find("--bogus"), std::string::npos);
}

TEST_F(RenderArguments, SweepExpandsToEveryRunIntoTheOutputDirectory) {
  const auto c = parse_render_arguments({(root_ / "sweep").string(), "--view", "velocity", "-o", (root_ / "out").string()});
  ASSERT_EQ(c.jobs.size(), 2u);
  EXPECT_EQ(c.jobs[0].label, "v0.05");
  EXPECT_EQ(c.jobs[1].output, (root_ / "out" / "v0.10.mp4").string());
  EXPECT_EQ(c.jobs[0].options.views.at(0), ViewKind::velocity);
}

TEST_F(RenderArguments, SupplementalMakesTheStudySet) {
  const auto c = parse_render_arguments({run_, "--supplemental", (root_ / "paper").string()});
  ASSERT_EQ(c.jobs.size(), 4u);
  EXPECT_EQ(c.jobs[0].output, (root_ / "paper/videos/supplemental/pulse-propagation.mp4").string());
  EXPECT_EQ(c.jobs[1].options.views.at(0), ViewKind::force_chains);
  EXPECT_EQ(c.jobs[2].options.magnify, 40.0);
  EXPECT_GT(c.jobs[2].options.bottom_fraction, 0.0);
  EXPECT_EQ(c.jobs[3].options.views.at(0), ViewKind::velocity);
}

TEST_F(RenderArguments, SingleRunWithOptions) {
  const auto c = parse_render_arguments({run_, "--view", "force-chains", "--view", "displacement", "--size", "640x360",
                                         "--fps", "24", "--magnify", "20", "--still", "5", "-o",
                                         (root_ / "still.png").string()});
  ASSERT_EQ(c.jobs.size(), 1u);
  EXPECT_EQ(c.jobs[0].options.views.size(), 2u);
  EXPECT_EQ(c.jobs[0].options.width, 640);
  EXPECT_EQ(c.jobs[0].options.fps, 24);
  EXPECT_EQ(c.jobs[0].options.magnify, 20.0);
  EXPECT_EQ(c.jobs[0].still, 5);
}
