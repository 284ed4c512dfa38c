// crater sweep on a small bed: every run writes its series and summary, sweep.csv has one
// row per speed, and the peak force grows with the impact speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/read_text.hpp"

namespace fs = std::filesystem;

namespace {
int run(const std::string& cmd) { return WEXITSTATUS(std::system(cmd.c_str())); }

std::vector<std::vector<double>> read_csv(const fs::path& p, std::string* header) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

TEST(Sweep, FiveSpeedsFromOneBed) {
  const fs::path dir = fs::temp_directory_path() / "crater_sweep_test";
  fs::remove_all(dir);
  const std::string cmd = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " sweep " + CRATER_SOURCE_DIR +
                          "/tests/data/sweep_small_2d.toml --v0-over-va 0.004,0.008,0.015,0.03,0.06 -o '" + (dir / "sweep").string() +
                          "' > '" + (dir / "out.txt").string() + "' 2>&1";
  fs::create_directories(dir);
  ASSERT_EQ(run(cmd), 0) << std::ifstream(dir / "out.txt").rdbuf();
  std::string header;
  auto rows = read_csv(dir / "sweep" / "sweep.csv", &header);
  EXPECT_EQ(header, "v0_over_va,v0,b_study,b_measured,f_max,f_max_over_knd,time_to_peak,penetration_depth,stop_time,max_overlap_over_d,run_time");
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].size(), 11u);
    EXPECT_GT(rows[k][4], 0.0) << "F_max of run " << k;
    if (k > 0) {
      EXPECT_GT(rows[k][0], rows[k - 1][0]);
      EXPECT_GT(rows[k][4], rows[k - 1][4]) << "F_max must grow with V0";
    }
  }
  for (const char* sub : {"v0va_0.0040", "v0va_0.0080", "v0va_0.0150", "v0va_0.0300", "v0va_0.0600"}) {
    for (const char* f : {"intruder.csv", "wall.csv", "energy.csv", "summary.csv", "reference.h5", "log.txt"})
      EXPECT_TRUE(fs::exists(dir / "sweep" / sub / f)) << sub << "/" << f;
  }
  // each run's scene.toml reproduces that run: crater info reads its own speed from it
  for (const auto& [sub, speed] : {std::pair<const char*, const char*>{"v0va_0.0040", "0.004"}, {"v0va_0.0600", "0.06"}}) {
    const fs::path out = dir / (std::string(sub) + "_info.txt");
    ASSERT_EQ(run(std::string(CRATER_BINARY) + " info '" + (dir / "sweep" / sub / "scene.toml").string() + "' > '" + out.string() + "' 2>&1"), 0);
    const std::string info = crater::test::read_text(out);
    EXPECT_NE(info.find(std::string("V0/V_a = ") + speed + ","), std::string::npos) << sub << ":\n" << info;
  }
  // the energy ledger of every impact closes to 1e-6 of its initial total (energy.csv's
  // total column, and crater analyze's recomputed sum of the channels)
  const std::string analyze = std::string(CRATER_BINARY) + " analyze '" + (dir / "sweep").string() + "' --no-plots > '" +
                              (dir / "analyze.txt").string() + "' 2>&1";
  ASSERT_EQ(run(analyze), 0) << std::ifstream(dir / "analyze.txt").rdbuf();
  for (const char* sub : {"v0va_0.0040", "v0va_0.0080", "v0va_0.0150", "v0va_0.0300", "v0va_0.0600"}) {
    std::string h;
    const auto energy = read_csv(dir / "sweep" / sub / "energy.csv", &h);
    ASSERT_GT(energy.size(), 10u) << sub;
    const double e0 = energy.front().back();
    double worst = 0;
    for (const auto& r : energy) worst = std::max(worst, std::fabs(r.back() - e0) / std::fabs(e0));
    EXPECT_LT(worst, 1e-6) << sub << ": energy.csv total drifts";
    const auto budget = read_csv(dir / "sweep" / sub / "plots" / "energy_budget.csv", &h);
    ASSERT_FALSE(budget.empty()) << sub;
    ASSERT_EQ(h.substr(h.rfind(',') + 1), "closure") << h;
    double worst_budget = 0;
    for (const auto& r : budget) worst_budget = std::max(worst_budget, std::fabs(r.back()));
    EXPECT_LT(worst_budget, 1e-6) << sub << ": crater analyze's energy budget does not close";
  }
  // the bed was prepared once and cached by its hash
  int cached = 0;
  for (auto& e : fs::directory_iterator(dir / "cache")) cached += e.path().extension() == ".h5";
  EXPECT_EQ(cached, 1);
}

TEST(Sweep, WithInSituVideoRunsOneImpactAtATime) {
  // Two runs rendering at once in one process crashed (VTK's OpenGL layer from two
  // threads); a scene with [[video]] now runs its impacts one after the other.
  const fs::path dir = fs::temp_directory_path() / "crater_sweep_video_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "video.toml") << crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml")
                                    << "\n[[video]]\nview = \"force-chains\"\ninterval = 200\nwidth = 160\nheight = 90\n";
  const std::string base = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " sweep '" +
                           (dir / "video.toml").string() + "' --v0-over-va 0.01,0.03 -o '" + (dir / "sweep").string() + "'";
  ASSERT_EQ(run(base + " > '" + (dir / "out.txt").string() + "' 2>&1"), 0) << crater::test::read_text(dir / "out.txt");
  EXPECT_NE(crater::test::read_text(dir / "out.txt").find("1 at a time"), std::string::npos);
  for (const char* r : {"v0va_0.0100", "v0va_0.0300"})
    EXPECT_GT(fs::file_size(dir / "sweep" / r / "videos" / "force-chains.mp4"), 0u) << r;
  // asking for two at once is refused before any work, naming the option
  EXPECT_EQ(run(base + " --jobs 2 > '" + (dir / "jobs.txt").string() + "' 2>&1"), 2);
  EXPECT_NE(crater::test::read_text(dir / "jobs.txt").find("--jobs 2:"), std::string::npos)
      << crater::test::read_text(dir / "jobs.txt");
}
