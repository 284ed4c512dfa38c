// crater prepare on a small 3D bed, with the scene's friction and poured frictionless
// ([bed] pour_mu = 0): both settle (FIRE) into beds that pass the undisturbed check with
// the real law, and the frictionless pour packs denser.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/read_text.hpp"

namespace fs = std::filesystem;

namespace {
struct Prepared {
  int status = -1;
  std::string out;
  double packing = 0, force_ratio = 1, largest_move = 1;
};

Prepared prepare(const fs::path& dir, const std::string& scene_text) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "bed.toml") << scene_text; }
  const std::string cmd = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " prepare '" +
                          (dir / "bed.toml").string() + "' -o '" + (dir / "bed").string() + "' > '" + (dir / "out.txt").string() +
                          "' 2>&1";
  Prepared p;
  p.status = WEXITSTATUS(std::system(cmd.c_str()));
  p.out = crater::test::read_text(dir / "out.txt");
  std::smatch m;
  if (std::regex_search(p.out, m, std::regex(R"(packing fraction ([0-9.]+), mean \|F\|/\(m g\) = ([0-9.e+-]+))"))) {
    p.packing = std::stod(m[1]);
    p.force_ratio = std::stod(m[2]);
  }
  if (std::regex_search(p.out, m, std::regex(R"(largest move ([0-9.e+-]+) D_p)"))) p.largest_move = std::stod(m[1]);
  return p;
}
}  // namespace

TEST(Prepare, FrictionalAndFrictionlessPoursBothEndStatic) {
  const std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/prepare_small_3d.toml");
  const fs::path root = fs::temp_directory_path() / "crater_prepare_test";
  const Prepared rough = prepare(root / "mu", scene);
  const Prepared smooth = prepare(root / "pour_mu_0", scene + "pour_mu = 0.0\n");
  for (const Prepared* p : {&rough, &smooth}) {
    ASSERT_EQ(p->status, 0) << p->out;
    EXPECT_LT(p->largest_move, 1e-6) << p->out;
    EXPECT_LT(p->force_ratio, 1e-8) << p->out;
    EXPECT_TRUE(fs::exists(root / (p == &rough ? "mu" : "pour_mu_0") / "bed" / "bed.h5"));
  }
  EXPECT_NE(rough.out.find("with friction mu = 0.5,"), std::string::npos) << rough.out;
  EXPECT_NE(smooth.out.find("with friction mu = 0 (no shear springs), checked at the run's dt with mu = 0.5"), std::string::npos)
      << smooth.out;
  // random loose (friction) against random close (frictionless) packing
  EXPECT_GT(smooth.packing, rough.packing + 0.02) << rough.out << smooth.out;
  // different pours, different beds: pour_mu is part of the bed hash
  int cached = 0;
  for (const char* sub : {"mu", "pour_mu_0"})
    for (auto& e : fs::directory_iterator(root / sub / "cache")) cached += e.path().extension() == ".h5";
  EXPECT_EQ(cached, 2);
  fs::remove_all(root);
}
