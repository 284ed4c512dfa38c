// `crater analyze` reading frames through io's open_snapshots: a synthetic run directory
// with a run.h5 written by io's archive sink. Built only when crater_io is (io/ merged).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "analysis/csv_table.hpp"
#include "io/hdf5_archive_sink.hpp"
#include "png_check.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"
#include "synthetic_run.hpp"

using namespace crater;
namespace fs = std::filesystem;

TEST(AnalyzeArchive, CommandReadsFramesFromRunH5) {
  const fs::path dir = fs::path(CRATER_TEST_OUTPUT_DIR) / "analyze_archive";
  fs::remove_all(dir);
  const auto truth = test::write_synthetic_run(dir.string(), 0.03);
  const Scene scene = load_scene((dir / "scene.toml").string());
  const DerivedParameters derived = derive_parameters(scene);
  const double a_peak = truth.f_max_time + 6e-3;
  const test::SyntheticFrames frames(0.05, 26, a_peak, 5e-3);
  {
    Hdf5ArchiveSink sink(1);
    sink.begin(RunInfo{&scene, &derived, dir.string()});
    for (std::size_t f = 0; f < frames.frame_count(); ++f) {
      Snapshot s = frames.read(f);
      s.step = static_cast<std::int64_t>(f);
      sink.write(s);
    }
    sink.end();
  }
  ASSERT_TRUE(fs::exists(dir / "run.h5"));

  std::string output;
  FILE* p = popen(("env -u DISPLAY " + std::string(CRATER_BINARY) + " analyze " + dir.string() + " 2>&1").c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) output += buf;
  ASSERT_EQ(WEXITSTATUS(pclose(p)), 0) << output;

  const fs::path plots = dir / "plots";
  const auto an = analysis::read_csv((plots / "anisotropy.csv").string());
  ASSERT_EQ(an.rows(), frames.frame_count()) << output;
  const double bin_width = 2 * M_PI / 36, smoothing = std::sin(bin_width) / bin_width;
  for (std::size_t i = 0; i < an.rows(); ++i) {
    EXPECT_NEAR(an.column("time_s")[i], frames.frame_time(i), 1e-15);
    EXPECT_NEAR(an.column("a_n")[i], smoothing * frames.anisotropy_at(frames.frame_time(i)), 1e-4);
  }
  const auto map = analysis::read_csv((plots / "dissipation_map.csv").string());
  double total = 0;
  for (double e : map.column("dissipated_J")) total += e;
  EXPECT_DOUBLE_EQ(total, 5.0);
  for (const char* png : {"anisotropy.png", "anisotropy_direction.png", "dissipation_map.png"}) {
    const auto img = test::read_png((plots / png).string());
    EXPECT_TRUE(img.valid) << png;
    EXPECT_GT(img.distinct_colours(), 10u) << png;
  }
}
