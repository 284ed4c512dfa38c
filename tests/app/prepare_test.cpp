// crater prepare on a small 3D bed, with the scene's friction and poured frictionless
// ([bed] pour_mu = 0): both settle (FIRE) into beds that pass the undisturbed check with
// the real law, and the frictionless pour packs denser.
#include <gtest/gtest.h>

#include <cmath>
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
  double height = 0, packing = 0, coordination = 0, force_ratio = 1, torque_ratio = 1, largest_move = 1;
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
  if (std::regex_search(p.out, m,
                        std::regex(R"(bed: height ([0-9.]+) D_p, packing fraction ([0-9.]+), coordination number ([0-9.]+), mean \|F\|/\(m g\) = ([0-9.e+-]+), mean \|tau\|/\(r m g\) = ([0-9.e+-]+))"))) {
    p.height = std::stod(m[1]);
    p.packing = std::stod(m[2]);
    p.coordination = std::stod(m[3]);
    p.force_ratio = std::stod(m[4]);
    p.torque_ratio = std::stod(m[5]);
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

// [bed] source = "pack" at the study's parameters (grains of density 1, so round-off sets the
// floor of the settling near 1e-9): the bed reaches the target packing fraction within 0.005,
// as high as that packing of these grains fills (within 2%), and is static.
TEST(Prepare, PackedBedsReachTheirPackingFractionAndAreStatic) {
  const fs::path root = fs::temp_directory_path() / "crater_pack_test";
  // height the grains fill at the target, in D_p: 2D 500 pi (0.1^2 + 0.14^2) / (0.83 * 6 m),
  // 3D 1500 * 4/3 pi 0.1^3 / (0.62 * 1.6^2 m^2)
  struct Case {
    const char* file;
    double target, height;
  };
  const double h2 = 500 * M_PI * (0.01 + 0.0196) / (0.83 * 6.0) / 0.2, h3 = 1500 * 4.0 / 3.0 * M_PI * 1e-3 / (0.62 * 2.56) / 0.2;
  for (const auto& [file, target, height] : {Case{"pack_small_2d.toml", 0.83, h2}, Case{"pack_small_3d.toml", 0.62, h3}}) {
    SCOPED_TRACE(file);
    const std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data" / file);
    const Prepared p = prepare(root / file, scene);
    ASSERT_EQ(p.status, 0) << p.out;
    EXPECT_NEAR(p.packing, target, 0.005) << p.out;
    EXPECT_NEAR(p.height, height, 0.02 * height) << p.out;
    EXPECT_LT(p.largest_move, 1e-6) << p.out;
    // the study's "of the order of 1e-9": within the round-off floor of these short beds
    EXPECT_LT(p.force_ratio, 5e-9) << p.out;
    EXPECT_LT(p.torque_ratio, 5e-9) << p.out;
    EXPECT_GT(p.coordination, 3.0) << p.out;
    EXPECT_NE(p.out.find("packed at random to packing fraction"), std::string::npos) << p.out;
    // crater run of the scene takes the bed from the cache; its scene.toml is the scene as given
    // (a packed bed has no [bed] file to make absolute)
    const fs::path dir = root / file;
    { std::ofstream(dir / "run.toml") << scene << "\n[time]\nsteps = 10\n"; }
    const std::string run = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " run '" +
                            (dir / "run.toml").string() + "' -o '" + (dir / "run").string() + "' -q > '" +
                            (dir / "run.txt").string() + "' 2>&1";
    EXPECT_EQ(WEXITSTATUS(std::system(run.c_str())), 0) << crater::test::read_text(dir / "run.txt");
    EXPECT_EQ(crater::test::read_text(dir / "run" / "scene.toml"), crater::test::read_text(dir / "run.toml"));
  }
  fs::remove_all(root);
}
