// crater sweep on a small bed: every run writes its series and summary, sweep.csv has one
// row per speed, and the peak force grows with the impact speed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
  // the bed was prepared once and cached by its hash
  int cached = 0;
  for (auto& e : fs::directory_iterator(dir / "cache")) cached += e.path().extension() == ".h5";
  EXPECT_EQ(cached, 1);
}
