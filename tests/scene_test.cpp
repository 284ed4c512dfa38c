// Scene parsing and validation: every shipped scene parses; bad scenes fail with one line
// naming the key and exit status 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"
#include "sim/scene_schema.hpp"

namespace fs = std::filesystem;
using namespace crater;

namespace {

const char* kGood = R"([scene]
dimension = 2
[grains]
count = 100
diameters = [0.2, 0.28]
mass_smallest = 0.133
[box]
width = 4.0
height = 20.0
[contact]
k_n = 2e5
restitution = 0.9
[intruder]
v0_over_va = 0.03
)";

// Replace the line starting with `prefix` by `line` (or append `line` if prefix is empty).
std::string edit(const std::string& prefix, const std::string& line) {
  std::string s = kGood;
  if (prefix.empty()) return s + line + "\n";
  auto pos = s.find(prefix);
  EXPECT_NE(pos, std::string::npos) << prefix;
  auto end = s.find('\n', pos);
  return s.substr(0, pos) + line + s.substr(end);
}

std::string error_of(const std::string& text) {
  try {
    Scene s = parse_scene(text, "bad.toml");
    derive_parameters(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string run_capture(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  int st = pclose(p);
  *status = WEXITSTATUS(st);
  return out;
}

}  // namespace

TEST(Scene, EveryShippedSceneParsesAndDerives) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(CRATER_SOURCE_DIR) / "scenes")) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().string());
    Scene s = load_scene(e.path().string());
    DerivedParameters p = derive_parameters(s);
    EXPECT_GT(p.dt, 0);
    EXPECT_GT(p.t_col, p.dt);
    ++n;
  }
  EXPECT_GE(n, 6);
}

TEST(Scene, GoodSceneParses) {
  Scene s = parse_scene(kGood, "good.toml");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.grains.count, 100);
  EXPECT_NEAR(s.contact.k_t, 2e5 * 2.0 / 7.0, 1e-9);
  EXPECT_TRUE(s.intruder.present);
}

struct BadCase {
  const char* name;
  std::string text;
  const char* expected;  // regex the one-line message must match
};

TEST(Scene, BadScenesFailWithOneLineNamingTheKey) {
  const std::vector<BadCase> cases = {
      {"unknown key", edit("k_n = 2e5", "k_nn = 2e5"), R"(bad\.toml:11: unknown key 'k_nn' in \[contact\]; did you mean 'k_n'\?)"},
      {"unknown section", edit("[box]", "[boxx]"), R"(bad\.toml:7: unknown section \[boxx\]; did you mean \[box\]\?)"},
      {"wrong type", edit("count = 100", "count = \"many\""), R"(bad\.toml:4: \[grains\] count must be an integer)"},
      {"float for integer", edit("count = 100", "count = 100.5"), R"(\[grains\] count must be an integer)"},
      {"negative stiffness", edit("k_n = 2e5", "k_n = -2e5"), R"(bad\.toml:11: \[contact\] k_n = -200000: must be > 0)"},
      {"zero stiffness", edit("k_n = 2e5", "k_n = 0"), R"(\[contact\] k_n = 0: must be > 0)"},
      {"negative mu", edit("restitution = 0.9", "restitution = 0.9\nmu = -0.1"), R"(\[contact\] mu = -0.1: must be >= 0)"},
      {"e above 1", edit("restitution = 0.9", "restitution = 1.2"), R"(bad\.toml:12: \[contact\] restitution = 1.2: must be in \(0, 1\])"},
      {"e zero", edit("restitution = 0.9", "restitution = 0"), R"(\[contact\] restitution = 0: must be in \(0, 1\])"},
      {"e and gamma", edit("restitution = 0.9", "restitution = 0.9\ngamma_n = 600"), R"(give gamma_n or restitution, not both)"},
      {"bed too big", edit("count = 100", "count = 100000"), R"(bad\.toml:9: \[box\] height = 20 m: 100000 grains need a bed)"},
      {"dt above limit", edit("[intruder]", "[time]\ndt = 0.01\n[intruder]"), R"(\[time\] dt = 0\.01: above the stable limit)"},
      {"negative diameter", edit("diameters = [0.2, 0.28]", "diameters = [0.2, -0.28]"), R"(\[grains\] diameters = -0\.28: every diameter must be > 0)"},
      {"fractions sum", edit("mass_smallest = 0.133", "mass_smallest = 0.133\nfractions = [0.5, 0.6]"), R"(fractions must sum to 1)"},
      {"dimension", edit("dimension = 2", "dimension = 4"), R"(\[scene\] dimension = 4: must be 2 or 3)"},
      {"no mass", edit("mass_smallest = 0.133", ""), R"(needs density \(kg/m\^3\), mass_smallest \(kg\) or mass_per_area_smallest \(kg/m\^2, the study's m_g\))"},
      {"two masses", edit("mass_smallest = 0.133", "mass_smallest = 0.133\nmass_per_area_smallest = 0.1333"), R"(bad\.toml:\d+: \[grains\] mass_per_area_smallest: give one of density, mass_smallest and mass_per_area_smallest, not several)"},
      {"negative areal mass", edit("mass_smallest = 0.133", "mass_per_area_smallest = -1"), R"(\[grains\] mass_per_area_smallest = -1: must be > 0)"},
      {"pack without fraction", edit("", "[bed]\nsource = \"pack\""), R"(\[bed\] source: source = "pack" needs \[bed\] packing_fraction)"},
      {"packing fraction range", edit("", "[bed]\nsource = \"pack\"\npacking_fraction = 0.95"), R"(\[bed\] packing_fraction = 0\.95: must be in \(0\.1, 0\.9\))"},
      {"packing fraction for pour", edit("", "[bed]\npacking_fraction = 0.8"), R"(\[bed\] packing_fraction: packing_fraction is for source = "pack")"},
      {"box narrower than grain", edit("width = 4.0", "width = 0.1"), R"(\[box\] width = 0\.1: must exceed the largest grain diameter)"},
      {"bad law", edit("k_n = 2e5", "k_n = 2e5\nlaw = \"linear\""), R"(\[contact\] law = "linear": must be "hooke" or "hertz")"},
      {"bad dashpot", edit("k_n = 2e5", "k_n = 2e5\ndashpot = \"midpoint\""), R"(\[contact\] dashpot = "midpoint": must be "half_step" \(LAMMPS\) or "full_step")"},
      {"odd video size", edit("", "[[video]]\nview = \"force-chains\"\nwidth = 1921"), R"(\[\[video\]\] width = 1921: must be even)"},
      {"bad view", edit("", "[[video]]\nview = \"force-chain\""), R"(unknown view.*did you mean "force-chains")"},
      {"bad preset", edit("", "[[video]]\nview = \"force-chains\"\npreset = \"quick\""), R"(\[\[video\]\] preset = "quick": must be one of ultrafast, superfast, veryfast)"},
      {"syntax", edit("count = 100", "count = = 100"), R"(bad\.toml:4:\d+: TOML syntax error)"},
      {"disc in 3D", edit("dimension = 2", "dimension = 3").replace(std::string(kGood).find("[box]"), 0, "mass_model = \"disc\"\n"), R"(disc is for 2D scenes only)"},
      {"missing bed file", edit("", "[bed]\nsource = \"lammps_data\"\nfile = \"nope.data\""), R"(\[bed\] file = ".*nope\.data": no such file)"},
      {"mass model", edit("mass_smallest = 0.133", "mass_smallest = 0.133\nmass_model = \"cube\""), R"(mass_model = "cube": must be "sphere" or "disc")"},
      {"key before any section", "dimension = 2\n" + std::string(kGood), R"(bad\.toml:1: 'dimension' is outside any section; it belongs in \[scene\])"},
      {"key of two sections", "interval = 100\n" + std::string(kGood), R"('interval' is outside any section; it belongs in \[output\] or \[\[video\]\])"},
      {"video file with a directory", edit("", "[[video]]\nview = \"force-chains\"\nfile = \"/proc/x/a.mp4\""), R"(\[\[video\]\] file = "/proc/x/a\.mp4": must be a file name ending in \.mp4)"},
      {"video file not mp4", edit("", "[[video]]\nview = \"force-chains\"\nfile = \"a.avi\""), R"(\[\[video\]\] file = "a\.avi": must be a file name ending in \.mp4)"},
      {"two videos one file", edit("", "[[video]]\nview = \"force-chains\"\n[[video]]\nview = \"force-chains\"\nwidth = 640"), R"(bad\.toml:\d+: \[\[video\]\] file = "force-chains\.mp4": another \[\[video\]\] already writes this file)"},
      {"v0 and ratio", edit("v0_over_va = 0.03", "v0_over_va = 0.03\nv0 = 3.0"), R"(give v0 or v0_over_va, not both)"},
      {"velocity and ratio", edit("v0_over_va = 0.03", "v0_over_va = 0.03\nvelocity = [0.0, -3.0]"), R"(bad\.toml:\d+: \[intruder\] velocity: give velocity or v0_over_va, not both)"},
      {"velocity zero", edit("v0_over_va = 0.03", "velocity = [0, 0]"), R"(\[intruder\] velocity = \[0, \.\.\.\]: must not be all 0)"},
      {"position of 3D in 2D", edit("v0_over_va = 0.03", "v0_over_va = 0.03\nposition = [1.0, 2.0, 0.0]"), R"(\[intruder\] position = 3 values: must have 2 \(x, y\) in a 2D scene)"},
      {"position outside", edit("v0_over_va = 0.03", "v0_over_va = 0.03\nposition = [5.0, 2.0]"), R"(\[intruder\] position = 5 \(x\): must lie inside the box, 0 to 4 m)"},
      {"position and gap", edit("v0_over_va = 0.03", "v0_over_va = 0.03\ngap_over_dp = 1\nposition = [2.0, 2.0]"), R"(\[intruder\] gap_over_dp: give position or gap_over_dp, not both)"},
      {"intruder type of a pour", edit("", "[bed]\nintruder_type = 3"), R"(\[bed\] intruder_type = 3: is for \[bed\] source = "lammps_data")"},
  };
  EXPECT_GE(cases.size(), 15u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    std::string msg = error_of(c.text);
    EXPECT_FALSE(msg.empty()) << "scene was accepted:\n" << c.text;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(std::regex_search(msg, std::regex(c.expected))) << "message: " << msg << "\nexpected: " << c.expected;
  }
}

TEST(Scene, BadSceneExitsWithStatusTwoAndWritesNothing) {
  fs::path dir = fs::temp_directory_path() / "crater_bad_scene_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml") << edit("k_n = 2e5", "k_nn = 2e5");
  int status = 0;
  std::string out = run_capture(std::string(CRATER_BINARY) + " info " + (dir / "bad.toml").string(), &status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("unknown key 'k_nn' in [contact]; did you mean 'k_n'?"), std::string::npos) << out;
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) { (void)e; ++files; }
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(Scene, DocsDescribeEveryKey) {
  std::ifstream in(fs::path(CRATER_SOURCE_DIR) / "docs" / "scenes.md");
  ASSERT_TRUE(in) << "docs/scenes.md is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  for (const auto& k : scene_keys()) {
    // Built by append: "literal" + std::string&& trips GCC 12's -Wrestrict false positive.
    const std::string row = std::string("| `").append(k.key).append("` |");
    const std::string head = std::string("[").append(k.section).append("]");
    EXPECT_NE(doc.find(head), std::string::npos) << head;
    EXPECT_NE(doc.find(row), std::string::npos) << k.section << "." << k.key << " is not in docs/scenes.md";
  }
}
