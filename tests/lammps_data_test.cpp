// LAMMPS data files (sim/lammps_data.hpp) by LAMMPS's convention: the density column per
// volume in 2D disc mode too, types that are grains unless [bed] intruder_type says, the
// intruder atom taken as it is, image flags and periodic remapping, the round trip of the
// writer to the bit (or the nearest double), and bad files refused with one line naming the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/lammps_data.hpp"
#include "sim/run_setup.hpp"
#include "sim/scene.hpp"
#include "tests/io/expect_input_error.hpp"

namespace fs = std::filesystem;
using namespace crater;

namespace {

class DataDir {
 public:
  DataDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / (std::string("crater_lammps_data_") + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~DataDir() { fs::remove_all(path_); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
    return path_ / name;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A 2D file as LAMMPS 29Sep2021's write_data gives it after `set density/disc 4.2335`:
// 3 rho_area / (4 r) in the density column (31.75125 for r = 0.1). Atom 3 is type 2 (the
// large size), atom 4 type 3 (an intruder, 0.8 m), and atom 2 outside the periodic box.
std::string disc_file(const std::string& atoms_header = "4 atoms\n3 atom types\n") {
  return "LAMMPS data file via write_data, version 29 Sep 2021, timestep = 0\n\n" + atoms_header +
         "\n0 2 xlo xhi\n-0.2 10 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n"
         "1 1 0.2 31.75125 0.3 0.1 0 0 0 0\n"
         "2 1 0.2 31.75125 2.5 0.1 0 0 0 0\n"
         "3 2 0.28 22.679464285714286 1.0 0.14 0 0 1 0\n"
         "4 3 0.8 7.9378125 1.0 2.0 0 0 0 0\n"
         "\nVelocities\n\n"
         "1 0.1 0 0 0 0 1.5\n2 0 0 0 0 0 0\n3 0 0 0 0 0 0\n4 0 -3 0 0 0 0.25\n";
}

std::string disc_scene(const fs::path& data, const std::string& bed_extra, int grains = 3) {
  return "[scene]\ndimension = 2\n[grains]\ncount = " + std::to_string(grains) +
         "\ndiameters = [0.2, 0.28]\ndensity = 4.2335\nmass_model = \"disc\"\n[box]\nwidth = 2.0\nheight = 10.0\n"
         "[contact]\nk_n = 2e5\nrestitution = 0.9\n[time]\nsteps = 10\n[bed]\nsource = \"lammps_data\"\nfile = \"" +
         data.string() + "\"\n" + bed_extra;
}


}  // namespace

TEST(LammpsData, DensityColumnIsPerVolumeInDiscModeToo) {
  DataDir dir;
  const LammpsData d = read_lammps_data(dir.write("bed.data", disc_file()).string());
  ASSERT_EQ(d.size(), 4u);
  // m = density 4/3 pi r^3 = 31.75125 * 4.18879e-3 = 0.133 kg = 4.2335 pi r^2
  EXPECT_NEAR(d.mass[0], 4.2335 * M_PI * 0.01, 1e-15);
  EXPECT_EQ(d.mass[0], lammps_mass(31.75125, 0.1));
  EXPECT_TRUE(d.image_flags);
  EXPECT_TRUE(d.velocities);
  EXPECT_EQ(d.image[3 * 2 + 1], 1);
  EXPECT_EQ(d.omega[3 * 0 + 2], 1.5);
}

TEST(LammpsData, TwoGrainTypesAreGrainsAndTheIntruderTypeIsTakenAsItIs) {
  DataDir dir;
  const fs::path data = dir.write("bed.data", disc_file());
  // Without intruder_type, the 0.8 m atom is a grain of no scene diameter: the message says what to set.
  {
    const Scene s = parse_scene(disc_scene(data, "", 4), (dir.path() / "a.toml").string());
    const std::string msg = crater::testing::input_error_message([&] { bed_from_lammps_data(s, derive_parameters(s)); });
    EXPECT_TRUE(std::regex_search(msg, std::regex(R"(bed\.data:15: atom id 4 \(type 3\): diameter 0\.8 m is none of the scene's \[grains\] diameters \(0\.2, 0\.28\); if it is the intruder, set \[bed\] intruder_type = 3)")))
        << msg;
  }
  const Scene s = parse_scene(disc_scene(data, "intruder_type = 3\n"), (dir.path() / "b.toml").string());
  ASSERT_TRUE(s.intruder.present);
  ASSERT_TRUE(s.intruder.from_data_file);
  EXPECT_EQ(*s.intruder.diameter, 0.8);
  EXPECT_EQ(*s.intruder.v0, 3.0);
  EXPECT_EQ(s.intruder.from_data_file->id, 4);
  EXPECT_EQ(s.intruder.from_data_file->mass, lammps_mass(7.9378125, 0.4));
  const DerivedParameters p = derive_parameters(s);
  EXPECT_EQ(p.intruder_mass, s.intruder.from_data_file->mass);
  const LammpsBed bed = bed_from_lammps_data(s, p);
  ASSERT_EQ(bed.grains.size(), 3u);  // types 1 and 2 both grains
  // atom 2 at x = 2.5 in a periodic box 2 m wide: remapped to 0.5 with image 1, as read_data does
  EXPECT_NEAR(bed.grains.position[3 * 1], 0.5, 1e-15);
  EXPECT_EQ(bed.grains.image[3 * 1], 1);
  EXPECT_EQ(bed.grains.image[3 * 2 + 1], 0);  // the non-periodic y flag reset
  std::string notes;
  for (const auto& n : bed.notes) notes += n + "\n";
  EXPECT_NE(notes.find("2 of type 1, 1 of type 2; the intruder: atom id 4 (type 3), taken as it is"), std::string::npos) << notes;
  EXPECT_NE(notes.find("1 coordinates outside the periodic box"), std::string::npos) << notes;
  EXPECT_NE(notes.find("1 non-zero image flags along non-periodic directions reset to 0"), std::string::npos) << notes;
  EXPECT_NE(notes.find("the mass model \"disc\" sets the inertia only, I = 1/2 m r^2"), std::string::npos) << notes;

  Snapshot empty;
  const IntruderPlacement ip = place_intruder(s, p, empty);
  EXPECT_EQ(ip.id, 4);
  EXPECT_EQ(ip.position[1], 2.0);
  EXPECT_EQ(ip.velocity[1], -3.0);
  EXPECT_EQ(ip.omega[2], 0.25);
  EXPECT_EQ(ip.mass, p.intruder_mass);
  // keys the file's intruder sets may not be given as well
  const std::string both = crater::testing::input_error_message([&] {
    parse_scene(disc_scene(data, "intruder_type = 3\n[intruder]\nv0 = 2.0\n"), (dir.path() / "c.toml").string());
  });
  EXPECT_TRUE(std::regex_search(both, std::regex(R"(c\.toml:\d+: \[intruder\] v0: the intruder is the data file's atom of type 3 .*remove v0)")))
      << both;
  const std::string two = crater::testing::input_error_message([&] {
    parse_scene(disc_scene(data, "intruder_type = 1\n"), (dir.path() / "d.toml").string());
  });
  EXPECT_TRUE(std::regex_search(two, std::regex(R"(\[bed\] intruder_type = 1: .*bed\.data holds 2 atoms of type 1; the intruder is one atom)")))
      << two;
}

TEST(LammpsData, MassesThatAreNotTheScenesAreRefused) {
  DataDir dir;
  // the same disc file read by a sphere-in-plane scene of density 4.2335: the grains are lighter
  const fs::path data = dir.write("bed.data", disc_file());
  std::string text = disc_scene(data, "intruder_type = 3\n");
  text.replace(text.find("mass_model = \"disc\""), 19, "mass_model = \"sphere\"");
  const Scene s = parse_scene(text, (dir.path() / "a.toml").string());
  const std::string msg = crater::testing::input_error_message([&] { bed_from_lammps_data(s, derive_parameters(s)); });
  EXPECT_TRUE(std::regex_search(
      msg, std::regex(R"(bed\.data:12: atom id 1 \(type 1\): mass 0\.13299\d* kg \(density column 31\.75125 per volume, .*\) is 7\.50*\d* times the scene's 0\.017733\d* kg for D = 0\.2 m \(\[grains\] density, mass_model "sphere")")))
      << msg;
}

// Remapping counts periods one by one, as LAMMPS does: x = 1e300 would never come back
// into the box (1e300 - 2 == 1e300) and crater run hung there, deaf to SIGTERM.
TEST(LammpsData, AnAtomFarOutsideThePeriodicBoxIsRefusedNotLoopedOn) {
  DataDir dir;
  std::string text = disc_file();
  text.replace(text.find("2 1 0.2 31.75125 2.5"), 20, "2 1 0.2 31.75125 1e300");
  text.replace(text.find("4 3 0.8 7.9378125 1.0"), 21, "4 3 0.8 7.9378125 -3e6");
  const fs::path data = dir.write("bed.data", text);
  const std::string intruder = crater::testing::input_error_message([&] {
    parse_scene(disc_scene(data, "intruder_type = 3\n"), (dir.path() / "a.toml").string());
  });
  EXPECT_TRUE(std::regex_search(intruder, std::regex(R"(bed\.data:15: the intruder \(atom id 4\): x = -3000000 lies more than 1048576 periods \(2 m\) from the periodic box$)")))
      << intruder;
  const Scene s = parse_scene(disc_scene(data, ""), (dir.path() / "b.toml").string());
  const std::string grain = crater::testing::input_error_message([&] { bed_from_lammps_data(s, derive_parameters(s)); });
  EXPECT_TRUE(std::regex_search(grain, std::regex(R"(bed\.data:13: atom id 2 \(type 1\): x = 1e\+300 lies more than 1048576 periods \(2 m\) from the periodic box$)")))
      << grain;
}

TEST(LammpsData, WriterRoundTripsMassesToTheBitOrTheNearestDouble) {
  DataDir dir;
  ParticleInit p;
  for (int k = 0; k < 200; ++k) {
    const double r = 0.1 + 0.0007 * k, x[3] = {0.01 * k, 0.3, 0}, v[3] = {0.1, -0.2, 0}, w[3] = {0, 0, 0.5 * k};
    p.add(k + 1, ParticleKind::grain, r, 4.2335 * M_PI * r * r * (1 + 1e-3 * k), x, v, w);
  }
  const double x[3] = {1, 5, 0};
  p.add(500, ParticleKind::intruder, 0.8, 42.0, x);
  const fs::path file = dir.path() / "bed.data";
  const int types = write_lammps_data(file.string(), p, {0, -0.3, -0.5}, {2, 10, 0.5});
  EXPECT_EQ(types, 201);  // one per grain diameter, then the intruder
  const LammpsData d = read_lammps_data(file.string());
  ASSERT_EQ(d.size(), p.size());
  std::size_t bitwise = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    // the nearest double where no density gives the mass exactly
    EXPECT_LE(std::fabs(d.mass[k] - p.mass[k]), std::nextafter(p.mass[k], INFINITY) - p.mass[k]) << k;
    bitwise += d.mass[k] == p.mass[k];
    EXPECT_EQ(d.radius[k], p.radius[k]) << k;
    EXPECT_EQ(d.omega[3 * k + 2], p.omega[3 * k + 2]) << k;
  }
  EXPECT_GT(bitwise, d.size() * 3 / 4);
  EXPECT_EQ(d.type.back(), 201);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(LammpsData, BadFilesAreRefusedWithOneLine) {
  DataDir dir;
  struct Case {
    const char* name;
    std::string text;
    const char* expected;
  };
  const std::string good = disc_file();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::vector<Case> cases = {
      {"atom count", disc_file("5 atoms\n3 atom types\n"), R"(bed\.data: the header says 5 atoms, the Atoms section holds 4)"},
      {"columns", replaced("1 1 0.2 31.75125 0.3 0.1 0 0 0 0", "1 1 0.2 31.75125 0.3 0.1"), R"(bed\.data:12: Atoms row has 6 columns; atom_style sphere has 7)"},
      {"image flags on some rows", replaced("1 1 0.2 31.75125 0.3 0.1 0 0 0 0", "1 1 0.2 31.75125 0.3 0.1 0"), R"(bed\.data:13: Atoms row has 10 columns, the first row 7)"},
      {"not a number", replaced("0.3 0.1 0 0 0 0", "0.3 y 0 0 0 0"), R"(bed\.data:12: coordinate y 'y' is not a number)"},
      {"type above the header's", replaced("4 3 0.8", "4 7 0.8"), R"(bed\.data:15: atom type '7' must be an integer from 1 to 3)"},
      {"zero diameter", replaced("1 1 0.2 ", "1 1 0 "), R"(bed\.data:12: diameter '0' must be a number > 0)"},
      {"duplicate id", replaced("2 1 0.2", "1 1 0.2"), R"(bed\.data:13: atom id 1 appears twice)"},
      {"unknown velocity id", replaced("4 0 -3 0", "9 0 -3 0"), R"(bed\.data:\d+: velocity for atom id 9, which the Atoms section does not hold)"},
      {"other atom style", replaced("Atoms # sphere", "Atoms # atomic"), R"(bed\.data:10: Atoms section of atom_style atomic; crater reads atom_style sphere)"},
      {"triclinic", replaced("-0.5 0.5 zlo zhi", "-0.5 0.5 zlo zhi\n0 0 0 xy xz yz"), R"(bed\.data:\d+: a triclinic box \(xy xz yz\))"},
      {"bonds", replaced("3 atom types", "3 atom types\n5 bonds"), R"(bed\.data:\d+: header '5 bonds': crater reads atom_style sphere files)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path f = dir.write("bed.data", c.text);
    const std::string msg = crater::testing::input_error_message([&] { read_lammps_data(f.string()); });
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(std::regex_search(msg, std::regex(c.expected))) << "message: " << msg << "\nexpected: " << c.expected;
  }
}
