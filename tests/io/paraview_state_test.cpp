// ParaView itself (Debian's 5.11, its Python modules unpacked beside VTK 9.1 by
// scripts/install-deps.sh) loads the state script of a crater run's vtu/ and renders it,
// as a user runs it without a display: /usr/bin/python3 vtu/crater_state.py --screenshot
// under xvfb-run. The run is small (2D and 3D): a row of grains resting on the wall and
// pressed together, with a force chain through it, and three grains in free flight above.
// The screenshot is checked pixel by pixel at the world points ParaView's camera maps:
// each free grain drawn at its centre and of its radius, a force-chain tube in the colours
// of the f_over_mean colour bar at every contact, background between, and the bar itself.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/derived_parameters.hpp"
#include "sim/lammps_data.hpp"
#include "tests/analysis/png_check.hpp"
#include "tests/io/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace crater;
using crater::testing::ScratchDir;

namespace {

using Rgb = std::array<int, 3>;

int difference(const Rgb& a, const Rgb& b) { return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]); }

struct Screenshot {
  crater::test::PngImage png;
  Rgb at(int column, int row) const {  // row 0 at the top (VTK's PNG rows start at the bottom)
    const std::size_t k = (static_cast<std::size_t>(png.height - 1 - row) * png.width + column) * 3;
    return {png.rgb[k], png.rgb[k + 1], png.rgb[k + 2]};
  }
};

// The colour bar: the longest vertical run of one column, in the right 40% of the image, of
// pixels that are neither background nor white (label text) and change smoothly from one
// row to the next. Returns its colours, top (strongest) first.
struct ColourBar {
  int column = -1, top = 0, bottom = 0;
  std::vector<Rgb> colours;
};
ColourBar find_colour_bar(const Screenshot& s, const Rgb& background) {
  ColourBar best;
  for (int x = s.png.width * 6 / 10; x < s.png.width; ++x) {
    int start = -1;
    for (int y = 0; y <= s.png.height; ++y) {
      bool in = false;
      if (y < s.png.height) {
        const Rgb c = s.at(x, y);
        in = difference(c, background) > 30 && difference(c, {255, 255, 255}) > 30 &&
             (start < 0 || y == start || difference(c, s.at(x, y - 1)) < 40);
      }
      if (in && start < 0) start = y;
      if (!in && start >= 0) {
        if (y - start > best.bottom - best.top) { best.column = x; best.top = start; best.bottom = y; }
        start = -1;
      }
    }
  }
  for (int y = best.top; y < best.bottom; ++y) best.colours.push_back(s.at(best.column, y));
  return best;
}

int distance_to_palette(const Rgb& c, const std::vector<Rgb>& palette) {
  int d = 1 << 30;
  for (const Rgb& p : palette) d = std::min(d, difference(c, p));
  return d;
}
// Where along the bar (0 at the strong end, 1 at the weak end) the colour nearest to c lies.
double place_on_bar(const Rgb& c, const std::vector<Rgb>& palette) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < palette.size(); ++k)
    if (difference(c, palette[k]) < difference(c, palette[best])) best = k;
  return static_cast<double>(best) / static_cast<double>(palette.size() - 1);
}
int luminance(const Rgb& c) { return 299 * c[0] + 587 * c[1] + 114 * c[2]; }

struct Bed {
  ParticleInit particles;
  std::vector<std::array<double, 3>> free_grains, contacts;  // centres; contact points between row grains
  std::size_t contact_count = 0;                              // grain-grain and wall
};

// A row of 12 grains (D = 0.2 m) along x on the wall, each pressed 1 mm into it and into
// its neighbour by 1 to 3 mm (forces that differ, so the tubes do), and three free grains
// moving above it; the row lies at y = 0.5 m in 3D.
Bed make_bed(int dim, double density) {
  Bed b;
  const double r = 0.1, m = grain_mass(dim, MassModel::sphere, density, 2 * r);
  const int v = dim - 1;
  double x = 0.4;
  std::int64_t id = 1;
  for (int i = 0; i < 12; ++i) {
    double p[3] = {x, 0.5, 0};
    p[v] = r - 1e-3;
    b.particles.add(id++, ParticleKind::grain, r, m, p);
    const double overlap = 1e-3 + 2e-3 * i / 10.0;
    if (i < 11) {
      std::array<double, 3> c = {x + r - 0.5 * overlap, 0.5, 0};
      c[v] = p[v];
      b.contacts.push_back(c);
      x += 2 * r - overlap;
    }
  }
  b.contact_count = 12 + 11;
  const double free[3][2] = {{0.8, 1.5}, {1.5, 2.0}, {2.2, 1.5}};
  for (int k = 0; k < 3; ++k) {
    double p[3] = {free[k][0], 0.5, 0}, u[3] = {0.3 * (k + 1), 0, 0};
    p[v] = free[k][1];
    b.particles.add(id++, ParticleKind::grain, r, m, p, u);
    b.free_grains.push_back({p[0], p[1], p[2]});
  }
  return b;
}

std::map<std::string, std::vector<std::string>> read_report(const fs::path& path, std::vector<std::array<double, 2>>& pixels) {
  std::map<std::string, std::vector<std::string>> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key, word;
    ls >> key;
    std::vector<std::string> words;
    while (ls >> word) words.push_back(word);
    if (key == "pixel") pixels.push_back({std::stod(words.at(0)), std::stod(words.at(1))});
    else out[key] = words;
  }
  return out;
}

class ParaviewState : public ::testing::TestWithParam<int> {};

TEST_P(ParaviewState, RendersGrainsChainsAndColourBar) {
  const int dim = GetParam();
  const fs::path paraview_python = CRATER_PARAVIEW_PYTHONPATH;
  ASSERT_TRUE(fs::exists(paraview_python / "paraview" / "simple.py"))
      << paraview_python << " holds no ParaView Python modules: scripts/install-deps.sh unpacks python3-paraview there";
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null 2>&1"), 0) << "xvfb-run missing: scripts/install-deps.sh installs xvfb";

  ScratchDir dir;
  const double density = 1000;
  const Bed bed = make_bed(dim, density);
  const std::array<double, 3> lo = {0, dim == 2 ? -0.2 : 0.0, dim == 2 ? -0.1 : -0.2};
  const std::array<double, 3> hi = {3.0, dim == 2 ? 4.0 : 1.0, dim == 2 ? 0.1 : 4.0};
  write_lammps_data((dir / "bed.data").string(), bed.particles, lo, hi);
  std::ofstream(dir / "scene.toml") << "[scene]\ndimension = " << dim << "\n[grains]\ncount = 15\ndiameters = [0.2]\ndensity = "
                                    << density << "\n[box]\nwidth = 3.0\n" << (dim == 3 ? "depth = 1.0\n" : "")
                                    << "height = 4.0\n[contact]\nk_n = 2.0e5\nrestitution = 0.9\n[time]\nsteps = 20\n"
                                    << "[bed]\nsource = \"lammps_data\"\nfile = \"bed.data\"\n[output]\nvtu_interval = 10\n";
  const std::string run = std::string(CRATER_BINARY) + " run " + (dir / "scene.toml").string() + " -o " + (dir / "run").string() +
                          " --quiet --threads 1";
  ASSERT_EQ(std::system(run.c_str()), 0) << run;
  const fs::path state = dir / "run" / "vtu" / "crater_state.py";
  ASSERT_TRUE(fs::exists(state));

  // The points whose pixels are checked: free grain centres, points 0.6 r and 1.6 r beside
  // the first one (inside, outside), the contact points, a point of empty space.
  std::vector<std::array<double, 3>> points = bed.free_grains;
  const int v = dim - 1;
  std::array<double, 3> inside = bed.free_grains[0], outside = bed.free_grains[0], empty = bed.free_grains[0];
  inside[0] += 0.06;
  outside[0] += 0.16;
  empty[v] = 0.9;  // between the row (top at 0.2 m) and the free grains (bottom at 1.4 m)
  points.push_back(inside);
  points.push_back(outside);
  points.push_back(empty);
  points.insert(points.end(), bed.contacts.begin(), bed.contacts.end());
  {
    std::ofstream p(dir / "points.txt");
    p.precision(17);
    for (const auto& q : points) p << q[0] << " " << q[1] << " " << q[2] << "\n";
  }
  const fs::path png = dir / "paraview.png", report = dir / "report.txt", log = dir / "paraview.log";
  const std::string command = "cd " + dir.path().string() + " && PYTHONPATH=" + paraview_python.string() +
                              " timeout 600 xvfb-run -a -s '-screen 0 1920x1080x24 -noreset' /usr/bin/python3 " CRATER_SOURCE_DIR
                              "/tests/io/paraview_state_check.py " + state.string() + " " + png.string() + " points.txt " +
                              report.string() + " > " + log.string() + " 2>&1";
  int status = std::system(command.c_str());
  if (status != 0) {  // xvfb-run -a can lose a race for a display number to a server started at the same moment
    std::ifstream l(log);
    std::stringstream text;
    text << l.rdbuf();
    if (text.str().find("Xvfb failed to start") != std::string::npos) status = std::system(command.c_str());
  }
  {
    std::ifstream l(log);
    std::stringstream text;
    text << l.rdbuf();
    ASSERT_EQ(status, 0) << command << "\n" << text.str();
  }

  std::vector<std::array<double, 2>> pixels;
  const auto facts = read_report(report, pixels);
  ASSERT_EQ(pixels.size(), points.size());
  EXPECT_EQ(facts.at("grains").at(0), "15");               // 15 points: every grain
  EXPECT_EQ(facts.at("force_chains").at(1), std::to_string(bed.contact_count));  // a line per contact
  EXPECT_EQ(facts.at("grains_representation").at(0), "Point_Gaussian");
  EXPECT_EQ(facts.at("grains_scale_array").at(0), "radius");
  EXPECT_EQ(facts.at("tubes_radius_array").at(0), "f_over_mean");
  EXPECT_EQ(facts.at("colour_bar_visible").at(0), "1");
  EXPECT_EQ(facts.at("colour_bar_title").at(0), "f_over_mean");

  Screenshot shot{crater::test::read_png(png.string())};
  ASSERT_TRUE(shot.png.valid);
  ASSERT_EQ(shot.png.width, 1920);
  ASSERT_EQ(shot.png.height, 1080);
  const Rgb background = shot.at(0, 0);
  EXPECT_LT(difference(shot.at(1919, 0), background), 3);
  const ColourBar bar = find_colour_bar(shot, background);
  ASSERT_GE(bar.bottom - bar.top, 150) << "no colour bar found";
  const Rgb strong = bar.colours.front(), weak = bar.colours.back();
  // Inferno: pale yellow at the strong end, near black at the weak end
  EXPECT_GT(strong[0], 200);
  EXPECT_GT(strong[1], 200);
  EXPECT_LT(weak[0] + weak[1] + weak[2], 120);

  auto pixel = [&](std::size_t k) {
    const int c = static_cast<int>(std::lround(pixels[k][0])), r = static_cast<int>(std::lround(pixels[k][1]));
    EXPECT_TRUE(c >= 0 && c < 1920 && r >= 0 && r < 1080) << "point " << k << " is off the screenshot";
    EXPECT_FALSE(c >= bar.column - 120 && c <= bar.column + 120 && r >= bar.top - 20 && r <= bar.bottom + 20)
        << "point " << k << " lies under the colour bar";
    return shot.at(std::clamp(c, 0, 1919), std::clamp(r, 0, 1079));
  };
  for (std::size_t k = 0; k < 3; ++k) {  // the free grains: drawn, and not in the chains' colours
    const Rgb c = pixel(k);
    EXPECT_GT(difference(c, background), 40) << "free grain " << k << " not drawn at its centre";
    EXPECT_GT(distance_to_palette(c, bar.colours), 30) << "free grain " << k << " has a force-chain colour";
  }
  EXPECT_GT(difference(pixel(3), background), 20) << "0.6 r from a grain's centre is not on the grain";
  EXPECT_LT(difference(pixel(4), background), 8) << "1.6 r from a grain's centre is not background";
  EXPECT_LT(difference(pixel(5), background), 8) << "empty space is not background";
  // The contacts, weakest to strongest: a tube at each, brighter with the force, from the
  // weak end of the bar's colours to its strong end. (The tubes are lit and seen through
  // the translucent grains, so their pixels are not the bar's colours exactly.)
  for (std::size_t k = 6; k < points.size(); ++k) {
    const Rgb c = pixel(k);
    EXPECT_GT(difference(c, background), 40) << "no force-chain tube at contact " << k - 6;
    if (k > 6) EXPECT_GT(luminance(c), luminance(pixel(k - 1))) << "contact " << k - 6 << " is not brighter than the weaker one before it";
  }
  EXPECT_GT(place_on_bar(pixel(6), bar.colours), 0.8) << "the weakest contact is not in the weak colours";
  EXPECT_LT(place_on_bar(pixel(points.size() - 1), bar.colours), 0.2) << "the strongest contact is not in the strong colours";
}

INSTANTIATE_TEST_SUITE_P(Runs, ParaviewState, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "d"; });

}  // namespace
