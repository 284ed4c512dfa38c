// crater run stops cleanly when an impact is too fast for the contacts (V0/V_a = 1.0 on
// the small test bed): exit status 1, one line naming the step, the grains and the fix,
// FAILED in the run directory, no summary.csv, and no NaN in any series written so far.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/read_text.hpp"

namespace fs = std::filesystem;


TEST(RunGuards, TooFastAnImpactStopsOnTheOverlapGuard) {
  const fs::path dir = fs::temp_directory_path() / "crater_run_guard_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  const std::string from = "v0_over_va = 0.03";
  ASSERT_NE(scene.find(from), std::string::npos);
  scene.replace(scene.find(from), from.size(), "v0_over_va = 1.0");
  std::ofstream(dir / "fast.toml") << scene;
  const std::string cmd = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " run '" +
                          (dir / "fast.toml").string() + "' -o '" + (dir / "run").string() + "' -q 2> '" +
                          (dir / "err.txt").string() + "'";
  const int status = WEXITSTATUS(std::system(cmd.c_str()));
  const std::string err = crater::test::read_text(dir / "err.txt");
  EXPECT_EQ(status, 1) << err;
  EXPECT_NE(err.find("overlap of grains"), std::string::npos) << err;
  EXPECT_NE(err.find("[guards] max_overlap"), std::string::npos) << err;
  EXPECT_NE(err.find("raise k_n, lower V0 or dt"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_TRUE(fs::exists(dir / "run" / "FAILED"));
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.csv")) << "a stopped run must not look complete";
  for (const char* f : {"intruder.csv", "energy.csv", "wall.csv"}) {
    const std::string text = crater::test::read_text(dir / "run" / f);
    EXPECT_FALSE(text.empty()) << f;
    EXPECT_EQ(text.find("nan"), std::string::npos) << f;
    EXPECT_EQ(text.find("inf"), std::string::npos) << f;
  }
  EXPECT_NE(crater::test::read_text(dir / "run" / "log.txt").find("largest overlap"), std::string::npos);
}

TEST(RunGuards, ASceneWithNothingToEndItIsRefusedBeforeTheBed) {
  // No intruder (nothing to come to rest) and no [time] steps: crater run refused it only
  // after preparing the bed, into a run directory with FAILED. Now: exit 2, nothing made.
  const fs::path dir = fs::temp_directory_path() / "crater_endless_scene_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  scene = scene.substr(0, scene.find("[intruder]")) + scene.substr(scene.find("[output]"));
  std::ofstream(dir / "endless.toml") << scene;
  const std::string cmd = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " run '" +
                          (dir / "endless.toml").string() + "' -o '" + (dir / "run").string() + "' -q 2> '" +
                          (dir / "err.txt").string() + "'";
  const int status = WEXITSTATUS(std::system(cmd.c_str()));
  const std::string err = crater::test::read_text(dir / "err.txt");
  EXPECT_EQ(status, 2) << err;
  EXPECT_NE(err.find("[time] steps: a scene without an [intruder] needs [time] steps or duration"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "run"));
  EXPECT_FALSE(fs::exists(dir / "cache")) << "no bed prepared";
}
