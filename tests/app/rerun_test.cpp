// crater run into the directory of an earlier run: what that run wrote goes first, so that
// nothing of it (a longer run's VTU frames, a video the scene no longer asks for, plots)
// passes for the new run's; files crater does not write stay.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/read_text.hpp"

namespace fs = std::filesystem;

TEST(RunDirectory, RerunRemovesTheEarlierRunsOutputsAndKeepsOtherFiles) {
  const fs::path dir = fs::temp_directory_path() / "crater_rerun_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "small.toml") << crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  const fs::path run = dir / "run";
  const std::string cmd = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " run '" +
                          (dir / "small.toml").string() + "' -o '" + run.string() + "' -q 2> '" +
                          (dir / "err.txt").string() + "'";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << crater::test::read_text(dir / "err.txt");
  // what a longer run with other outputs would have left, and files of the user's own
  for (const char* d : {"vtu", "videos/supplemental", "plots"}) fs::create_directories(run / d);
  const char* stale[] = {"vtu/frame_000099.vtu", "vtu/run.pvd", "videos/velocity.mp4", "videos/supplemental/force-chains.mp4",
                         "plots/report.txt", "plots/intruder_force.png", "FAILED", "run.h5"};
  const char* kept[] = {"notes.md", "bed.data", "vtu/my_view.pvsm", "plots/figure_for_paper.svg"};
  for (const char* f : stale) std::ofstream(run / f) << "stale\n";
  for (const char* f : kept) std::ofstream(run / f) << "mine\n";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << crater::test::read_text(dir / "err.txt");
  for (const char* f : stale) EXPECT_FALSE(fs::exists(run / f)) << f;
  for (const char* f : kept) EXPECT_EQ(crater::test::read_text(run / f), "mine\n") << f;
  EXPECT_FALSE(fs::exists(run / "videos")) << "emptied, so removed";
  EXPECT_TRUE(fs::exists(run / "summary.csv"));
  EXPECT_NE(crater::test::read_text(run / "log.txt").find("run directory: removed"), std::string::npos);
}
