// LAMMPS data files both ways, with the Debian `lmp` (29Sep2021):
// - Beds written by LAMMPS itself (write_data after `set density` or `set density/disc`,
//   two atom types for the two sizes, image flags from a periodic shift, random velocities
//   and spins, and in two cases an intruder atom of a third type) run in crater (`crater
//   run` of a scene with [bed] source = "lammps_data") and in LAMMPS from the input crater
//   writes for that scene (lammps_bed_input, the bed.in of crater prepare): after 2000 steps
//   every grain and the intruder agree to 1e-10 D_p, and every mass to 1e-15.
// - A bed crater writes (crater prepare: bed.data and bed.in) read by `lmp -in bed.in`:
//   every mass and diameter equal to crater's own (its checkpoint bed.h5) to 1e-15.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "bench/lammps_reference.hpp"
#include "io/snapshot_source.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/lammps_data.hpp"
#include "sim/lammps_input_script.hpp"
#include "tests/read_text.hpp"

namespace fs = std::filesystem;
using namespace crater;
using namespace crater::testing;

namespace {

constexpr double kDp = 0.2;  // m, the small diameter
constexpr long kSteps = 2000;

struct FileCase {
  const char* name;
  int dim;
  MassModel model;
  bool intruder;
};

// The LAMMPS input that makes the bed and writes it: a lattice of spacing 0.285 m, jittered,
// half the atoms type 2 (D = 0.28 m) at random, the rest type 1 (D = 0.2 m), shifted by
// 1.1 m along x so that atoms wrap (image flags 1), random velocities (about 0.3 m/s) and
// spins; the intruder (D = 0.8 m, same density) just above the bed moving down at 5 m/s.
std::string make_bed_input(const FileCase& c, double density) {
  const bool d2 = c.dim == 2;
  std::ostringstream o;
  o << "units si\ndimension " << c.dim << "\natom_style sphere\n";
  o << (d2 ? "boundary p f p\nregion box block 0 7.125 -0.3 20 -0.5 0.5 units box\n"
           : "boundary p p f\nregion box block 0 2.28 0 2.28 -0.3 20 units box\n");
  o << "create_box " << (c.intruder ? 3 : 2) << " box\n";
  o << (d2 ? "lattice sq 0.285 origin 0.5 0.5 0\nregion fill block 0 7.125 0 2.9 -0.1 0.1 units box\n"
           : "lattice sc 0.285 origin 0.5 0.5 0.5\nregion fill block 0 2.28 0 2.28 0 2.6 units box\n");
  o << "create_atoms 1 region fill\n";
  o << "set group all type/fraction 2 0.5 8123\n";
  o << "set type 1 diameter 0.2\nset type 2 diameter 0.28\n";
  const char* set_density = c.model == MassModel::disc ? "density/disc" : "density";
  o << "set type 1*2 " << set_density << " " << density << "\n";
  o << "displace_atoms all random 0.01 0.01 " << (d2 ? "0" : "0.01") << " 4567 units box\n";
  o << "displace_atoms all move 1.1 0 0 units box\n";
  o << "velocity all create " << (d2 ? "4e20" : "1e20") << " 4928 dist uniform\n";
  o << "variable w atom random(-2,2,771)\n";
  o << (d2 ? "set group all omega 0 0 v_w\n" : "set group all omega v_w v_w v_w\n");
  if (c.intruder) {
    o << (d2 ? "create_atoms 3 single 3.5 3.35 0 units box\n" : "create_atoms 3 single 1.1 1.2 3.1 units box\n");
    o << "group intruder type 3\nset type 3 diameter 0.8\nset type 3 " << set_density << " " << density << "\n";
    o << "velocity intruder set 0 " << (d2 ? "-5 0" : "0 -5") << " units box\n";
  }
  o << "write_data lammps.data\n";
  return o.str();
}

std::string scene_text(const FileCase& c, std::size_t grains, double density) {
  std::ostringstream o;
  o << "[scene]\nname = \"" << c.name << "\"\ndimension = " << c.dim << "\n";
  o << "[grains]\ncount = " << grains << "\ndiameters = [0.2, 0.28]\ndensity = " << density << "\n";
  if (c.dim == 2) o << "mass_model = \"" << (c.model == MassModel::disc ? "disc" : "sphere") << "\"\n";
  o << "[box]\nwidth = " << (c.dim == 2 ? "7.125" : "2.28\ndepth = 2.28") << "\nheight = 20.0\n";
  o << "[contact]\nk_n = 2.0e5\nrestitution = 0.7\ngamma_t_over_gamma_n = 0.5\nmu = 0.5\n";
  o << "[time]\nsteps = " << kSteps << "\n";
  o << "[bed]\nsource = \"lammps_data\"\nfile = \"lammps.data\"\n" << (c.intruder ? "intruder_type = 3\n" : "");
  o << "[output]\nhdf5_interval = " << kSteps << "\n";
  return o.str();
}

std::string with_final_dump(std::string input) {
  const auto run = input.rfind("run ${steps}");
  input.insert(run, final_dump_commands(kSteps));
  return input;
}

class LammpsWrittenBed : public ::testing::TestWithParam<FileCase> {};

TEST_P(LammpsWrittenBed, RunsInCraterAsInLammps) {
  if (!lammps_available()) GTEST_SKIP() << "lmp not installed (scripts/install-deps.sh installs it)";
  const FileCase c = GetParam();
  const double density = c.model == MassModel::disc ? 4.2335 : 1000.0;
  const fs::path dir = fs::temp_directory_path() / (std::string("crater_lammps_files_") + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "make.in") << make_bed_input(c, density);
    const std::string cmd = "cd '" + dir.string() + "' && lmp -in make.in -log none -screen none > make.out 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << crater::test::read_text(dir / "make.out");
  }
  const LammpsData file = read_lammps_data((dir / "lammps.data").string());
  std::size_t grains = 0, wrapped = 0;
  for (std::size_t k = 0; k < file.size(); ++k) {
    grains += file.type[k] != 3;
    wrapped += file.image[3 * k] != 0;
  }
  ASSERT_TRUE(file.image_flags && file.velocities);
  ASSERT_GT(wrapped, 0u) << "the shifted bed should carry image flags";
  std::ofstream(dir / "scene.toml") << scene_text(c, grains, density);

  const std::string run = std::string(CRATER_BINARY) + " run '" + (dir / "scene.toml").string() + "' -o '" + (dir / "run").string() +
                          "' --quiet --threads 1 > '" + (dir / "crater.out").string() + "' 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << crater::test::read_text(dir / "crater.out");
  const std::string log = crater::test::read_text(dir / "run" / "log.txt");
  EXPECT_NE(log.find("density (kg/m^3, per volume as LAMMPS"), std::string::npos) << log;
  EXPECT_NE(log.find("ix iy iz"), std::string::npos) << log;
  if (c.intruder) {
    EXPECT_NE(log.find("taken as it is"), std::string::npos) << log;
    // it hit the bed within the 2000 steps: summary.csv's peak contact force
    std::istringstream summary(crater::test::read_text(dir / "run" / "summary.csv"));
    std::string header, row;
    std::getline(summary, header);
    std::getline(summary, row);
    const auto column = [](const std::string& line, std::size_t k) {
      std::istringstream ls(line);
      std::string cell;
      for (std::size_t i = 0; i <= k; ++i) std::getline(ls, cell, ',');
      return cell;
    };
    std::size_t f_max = 0;
    while (column(header, f_max) != "f_max" && f_max < 30) ++f_max;
    EXPECT_GT(std::stod(column(row, f_max)), 0.0) << header << "\n" << row;
  }
  const auto frames = open_snapshots((dir / "run").string());
  ASSERT_EQ(frames->frame_count(), 2u);
  const Snapshot s = frames->read(1);
  ASSERT_EQ(s.step, kSteps);

  const Scene scene = load_scene((dir / "scene.toml").string());
  const DerivedParameters p = derive_parameters(scene);
  const LammpsResult ref = run_lammps_input(with_final_dump(lammps_bed_input(scene, p, "../lammps.data", kSteps)),
                                            (dir / "lammps").string(), kSteps);
  ASSERT_EQ(s.particle_count(), ref.atoms.size());
  ASSERT_EQ(s.particle_count(), file.size());
  double worst = 0, worst_intruder = -1, worst_mass = 0;
  long long worst_id = -1;
  for (std::size_t k = 0; k < s.particle_count(); ++k) {
    const LammpsAtom& a = ref.atoms.at(s.id[k]);
    double err = 0;
    for (int d = 0; d < c.dim; ++d) err = std::max(err, std::fabs(s.nearest_image(d, s.position[3 * k + d] - a.x[d])));
    if (s.kind[k] == ParticleKind::intruder) worst_intruder = err / kDp;
    if (err / kDp > worst) { worst = err / kDp; worst_id = s.id[k]; }
    worst_mass = std::max(worst_mass, std::fabs(s.mass[k] - a.mass) / a.mass);
  }
  std::printf("[%s] %zu atoms, %zu with image flags: max |dx|/D_p = %.3g (id %lld), intruder %.3g, max mass difference %.3g\n",
              c.name, file.size(), wrapped, worst, worst_id, worst_intruder, worst_mass);
  RecordProperty("max_position_error_over_dp", std::to_string(worst));
  EXPECT_LT(worst, 1e-10) << "atom id " << worst_id;
  if (c.intruder) {
    EXPECT_GE(worst_intruder, 0.0) << "the intruder is missing from crater's frame";
    EXPECT_LT(worst_intruder, 1e-10);
  }
  EXPECT_LT(worst_mass, 1e-15);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, LammpsWrittenBed,
                         ::testing::Values(FileCase{"disc_2d", 2, MassModel::disc, false},
                                           FileCase{"sphere_2d_intruder", 2, MassModel::sphere, true},
                                           FileCase{"sphere_3d", 3, MassModel::sphere, false},
                                           FileCase{"sphere_3d_intruder", 3, MassModel::sphere, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// crater prepare's bed.data read by LAMMPS through bed.in (no step run): LAMMPS's masses
// and diameters are crater's to the last bit or within 1e-15.
void expect_lammps_reads_crater_bed(const std::string& name, const std::string& scene) {
  const fs::path dir = fs::temp_directory_path() / ("crater_bed_in_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bed.toml") << scene;
  const std::string prepare = "CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " prepare '" +
                              (dir / "bed.toml").string() + "' -o '" + (dir / "bed").string() + "' --quiet --threads 1 > '" +
                              (dir / "prepare.out").string() + "' 2>&1";
  ASSERT_EQ(std::system(prepare.c_str()), 0) << crater::test::read_text(dir / "prepare.out");
  ASSERT_TRUE(fs::exists(dir / "bed" / "bed.in"));
  // bed.in as written, with the mass and diameter dump after its (empty) run
  std::ofstream(dir / "bed" / "check.in") << "include bed.in\nwrite_dump all custom masses.dump id mass diameter modify format float %.17g sort id\n";
  const std::string lmp = "cd '" + (dir / "bed").string() + "' && lmp -var steps 0 -in check.in -log none -screen none > lmp.out 2>&1";
  ASSERT_EQ(std::system(lmp.c_str()), 0) << crater::test::read_text(dir / "bed" / "lmp.out");

  const CheckpointState st = read_checkpoint((dir / "bed" / "bed.h5").string(), "");
  std::map<long long, std::pair<double, double>> lammps;  // id -> mass, diameter
  std::ifstream dump(dir / "bed" / "masses.dump");
  std::string line;
  while (std::getline(dump, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
  long long id;
  double m, d;
  while (dump >> id >> m >> d) lammps[id] = {m, d};
  ASSERT_EQ(lammps.size(), st.id.size());
  double worst_mass = 0, worst_diameter = 0;
  std::size_t bitwise = 0;
  for (std::size_t k = 0; k < st.id.size(); ++k) {
    const auto [lm, ld] = lammps.at(st.id[k]);
    worst_mass = std::max(worst_mass, std::fabs(lm - st.mass[k]) / st.mass[k]);
    worst_diameter = std::max(worst_diameter, std::fabs(ld - 2 * st.radius[k]) / (2 * st.radius[k]));
    bitwise += lm == st.mass[k];
  }
  std::printf("[%s] %zu grains read by lmp -in bed.in: max relative mass difference %.3g (%zu bitwise equal), diameter %.3g\n",
              name.c_str(), st.id.size(), worst_mass, bitwise, worst_diameter);
  EXPECT_LE(worst_mass, 1e-15);
  EXPECT_LE(worst_diameter, 1e-15);
  fs::remove_all(dir);
}

TEST(CraterWrittenBed, LammpsReadsTheMassesAndDiameters2DDisc) {
  if (!lammps_available()) GTEST_SKIP() << "lmp not installed (scripts/install-deps.sh installs it)";
  expect_lammps_reads_crater_bed(
      "disc_2d", "[scene]\ndimension = 2\n[grains]\ncount = 120\ndiameters = [0.2, 0.28]\nmass_smallest = 0.133\n"
                 "mass_model = \"disc\"\n[box]\nwidth = 2.4\nheight = 12.0\n[contact]\nk_n = 2.0e5\nrestitution = 0.9\n"
                 "[bed]\nlayers = 2\n");
}

TEST(CraterWrittenBed, LammpsReadsTheMassesAndDiameters3D) {
  if (!lammps_available()) GTEST_SKIP() << "lmp not installed (scripts/install-deps.sh installs it)";
  expect_lammps_reads_crater_bed(
      "sphere_3d", "[scene]\ndimension = 3\n[grains]\ncount = 150\ndiameters = [0.2, 0.24]\ndensity = 2500\n"
                   "[box]\nwidth = 1.0\ndepth = 1.0\nheight = 12.0\n[contact]\nk_n = 2.0e5\nrestitution = 0.9\n"
                   "[bed]\nlayers = 2\n");
}

}  // namespace
