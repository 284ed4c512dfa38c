// LAMMPS dumps: run LAMMPS (`lmp`, skipped when absent) on a small 2D settling bed,
// read its dumps with crater's reader, and compare against the dump text parsed here
// independently; bad dumps are refused naming the file and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/lammps_snapshot_source.hpp"
#include "io/snapshot_source.hpp"
#include "sim/scene.hpp"
#include "tests/io/expect_input_error.hpp"
#include "tests/io/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace crater;
using crater::testing::ScratchDir;
using crater::testing::expect_input_error;

namespace {

// One frame of a dump as plain text tables: the timestep, the time and the rows by column name.
struct TextFrame {
  long long step = 0;
  double time = 0;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  double get(std::size_t row, const std::string& name) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return rows[row][c];
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

std::vector<TextFrame> parse_dump_text(const fs::path& path) {
  std::ifstream in(path);
  std::vector<TextFrame> frames;
  TextFrame frame;
  std::size_t count = 0;
  for (std::string line; std::getline(in, line);) {
    if (line == "ITEM: TIME") { in >> frame.time; std::getline(in, line); }
    else if (line == "ITEM: TIMESTEP") { in >> frame.step; std::getline(in, line); }
    else if (line.rfind("ITEM: NUMBER OF", 0) == 0) { in >> count; std::getline(in, line); }
    else if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      std::istringstream names(line.substr(line.find(' ', 6) + 1));
      for (std::string w; names >> w;) frame.columns.push_back(w);
      for (std::size_t r = 0; r < count; ++r) {
        std::getline(in, line);
        std::istringstream values(line);
        std::vector<double> row;
        for (std::string w; values >> w;) row.push_back(std::strtod(w.c_str(), nullptr));
        frame.rows.push_back(row);
      }
      frames.push_back(frame);
      frame = TextFrame{};
    }
  }
  return frames;
}

bool have_lammps() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

void run_lammps(const fs::path& dir) {
  fs::copy_file(CRATER_SOURCE_DIR "/tests/io/lammps/in.settle_2d", dir / "in.settle_2d");
  const std::string command = "cd " + dir.string() + " && lmp -in in.settle_2d -log none -screen none";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

const char* kCustomHeader =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n-0.5 0.5\n";

}  // namespace

TEST(LammpsDump, ReaderMatchesTheDumpText) {
  if (!have_lammps()) GTEST_SKIP() << "lmp not found";
  ScratchDir dir;
  run_lammps(dir.path());
  const auto grains = parse_dump_text(dir / "grains.dump");
  const auto contacts = parse_dump_text(dir / "contacts.dump");
  ASSERT_EQ(grains.size(), 31u);
  ASSERT_EQ(contacts.size(), 31u);

  auto source = open_snapshots((dir / "grains.dump").string(), (dir / "contacts.dump").string());
  ASSERT_EQ(source->frame_count(), 31u);
  std::size_t touching_total = 0, with_tangential = 0;
  for (std::size_t f = 0; f < grains.size(); ++f) {
    const Snapshot s = source->read(f);
    const TextFrame& g = grains[f];
    const TextFrame& c = contacts[f];
    ASSERT_EQ(s.step, g.step);
    ASSERT_EQ(s.time, g.time);
    ASSERT_EQ(s.dimension, 2);
    ASSERT_EQ(s.particle_count(), g.rows.size());
    std::map<long long, std::size_t> index_of;
    for (std::size_t r = 0; r < g.rows.size(); ++r) {
      ASSERT_EQ(s.id[r], static_cast<long long>(g.get(r, "id")));
      index_of[s.id[r]] = r;
      ASSERT_EQ(s.position[3 * r], g.get(r, "x"));
      ASSERT_EQ(s.position[3 * r + 1], g.get(r, "y"));
      ASSERT_EQ(s.position[3 * r + 2], g.get(r, "z"));
      ASSERT_EQ(s.velocity[3 * r + 1], g.get(r, "vy"));
      ASSERT_EQ(s.omega[3 * r + 2], g.get(r, "omegaz"));
      ASSERT_EQ(s.radius[r], g.get(r, "radius"));
      ASSERT_EQ(s.mass[r], g.get(r, "mass"));
    }
    // Every touching pair of the dump, in order, with its total force split exactly.
    std::size_t k = 0;
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      const std::size_t i = index_of.at(static_cast<long long>(c.get(r, "c_pp[1]")));
      const std::size_t j = index_of.at(static_cast<long long>(c.get(r, "c_pp[2]")));
      const double dist = c.get(r, "c_pl[1]");
      if (dist >= s.radius[i] + s.radius[j]) continue;
      ASSERT_LT(k, s.contact_count());
      ASSERT_EQ(s.contact_i[k], static_cast<std::int32_t>(i));
      ASSERT_EQ(s.contact_j[k], static_cast<std::int32_t>(j));
      EXPECT_NEAR(s.overlap[k], s.radius[i] + s.radius[j] - dist, 1e-15);
      const double f[3] = {c.get(r, "c_pl[2]") + c.get(r, "c_pl[5]"), c.get(r, "c_pl[3]") + c.get(r, "c_pl[6]"),
                           c.get(r, "c_pl[4]") + c.get(r, "c_pl[7]")};
      const double scale = std::abs(f[0]) + std::abs(f[1]) + std::abs(f[2]);
      for (int a = 0; a < 3; ++a) ASSERT_NEAR(s.force_normal[3 * k + a] + s.force_tangential[3 * k + a], f[a], 1e-13 * scale);
      // The normal part lies along x_i - x_j, the tangential part across it.
      double d[3] = {s.position[3 * i] - s.position[3 * j], s.position[3 * i + 1] - s.position[3 * j + 1], 0.0};
      const double width = s.box_hi[0] - s.box_lo[0];   // periodic in x: the nearest image
      d[0] -= width * std::round(d[0] / width);
      const double* fn = &s.force_normal[3 * k];
      const double* ft = &s.force_tangential[3 * k];
      EXPECT_NEAR(fn[0] * d[1] - fn[1] * d[0], 0.0, 1e-12 * scale);
      EXPECT_NEAR(ft[0] * d[0] + ft[1] * d[1], 0.0, 1e-12 * scale);
      // LAMMPS's own normal part (fx fy fz of a granular pair) is the projection.
      EXPECT_NEAR(fn[0], c.get(r, "c_pl[2]"), 1e-9 * scale);
      EXPECT_NEAR(fn[1], c.get(r, "c_pl[3]"), 1e-9 * scale);
      with_tangential += std::abs(c.get(r, "c_pl[5]")) > 0;
      ++k;
    }
    ASSERT_EQ(k, s.contact_count());
    touching_total += k;
  }
  EXPECT_GT(touching_total, 1000u);
  EXPECT_GT(with_tangential, 100u);
}

TEST(LammpsDump, GrainsWithoutContactsAndWithoutOptionalColumns) {
  ScratchDir dir;
  write_text(dir / "g.dump", std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz radius\n"
                                                          "1 1 0.1 0.2 0.3 1 2 3 0.1\n2 1 0.5 0.6 0.7 4 5 6 1.0\n");
  LammpsSnapshotSource source((dir / "g.dump").string());
  ASSERT_EQ(source.frame_count(), 1u);
  const Snapshot s = source.read(0);
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.step, 100);
  EXPECT_TRUE(std::isnan(s.time));   // no ITEM: TIME in the dump
  EXPECT_TRUE(s.omega.empty());
  EXPECT_EQ(s.kind[1], ParticleKind::intruder);   // 10 x the smallest radius
  EXPECT_EQ(s.periodic, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(s.contact_count(), 0u);
}

TEST(LammpsDump, DisplacementsFromTheFirstFrameAcrossThePeriodicSide) {
  ScratchDir dir;
  // atom 1 crosses x = 1 (periodic) between the frames, atom 2 falls by 0.25 (wall axis y)
  const std::string second = "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n-0.5 0.5\n";
  write_text(dir / "m.dump", std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz radius\n"
                                                          "1 1 0.95 0.5 0 0 0 0 0.01\n2 1 0.5 0.75 0 0 0 0 0.01\n" +
                                 second + "ITEM: ATOMS id type x y z vx vy vz radius\n"
                                          "2 1 0.5 0.5 0 0 0 0 0.01\n1 1 0.05 0.5 0 0 0 0 0.01\n");
  LammpsSnapshotSource source((dir / "m.dump").string());
  const Snapshot first = source.read(0), later = source.read(1);
  ASSERT_EQ(first.displacement.size(), 6u);
  for (double u : first.displacement) EXPECT_EQ(u, 0.0);
  ASSERT_EQ(later.displacement.size(), 6u);
  // rows come in the dump's order: atom 2 first in the second frame
  EXPECT_EQ(later.id[0], 2);
  EXPECT_NEAR(later.displacement[0], 0.0, 1e-15);
  EXPECT_NEAR(later.displacement[1], -0.25, 1e-15);
  EXPECT_NEAR(later.displacement[3], 0.1, 1e-15) << "through the periodic side, not -0.9";
  EXPECT_NEAR(later.displacement[4], 0.0, 1e-15);
}

TEST(LammpsDump, SaysWhatAViewNeedsThatTheDumpsLack) {
  ScratchDir dir;
  write_text(dir / "g.dump", std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz radius\n"
                                                          "1 1 0.1 0.2 0.3 1 2 3 0.1\n2 1 0.5 0.6 0.7 4 5 6 0.1\n");
  LammpsSnapshotSource source((dir / "g.dump").string());
  SnapshotFields contacts, dissipation, velocities;
  contacts.contacts = true;
  dissipation.dissipation = true;
  velocities.velocities = velocities.displacements = true;
  EXPECT_NE(source.missing(contacts).find("--local-dump"), std::string::npos) << source.missing(contacts);
  EXPECT_NE(source.missing(dissipation).find("run.h5"), std::string::npos) << source.missing(dissipation);
  EXPECT_EQ(source.missing(velocities), "");
}

TEST(LammpsDump, MissingColumnIsNamed) {
  ScratchDir dir;
  const fs::path custom = dir / "no_radius.dump";
  write_text(custom, std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz\n1 1 0 0 0 0 0 0\n2 1 1 1 0 0 0 0\n");
  expect_input_error([&] { open_snapshots(custom.string()); }, {custom.string(), "'radius'"});

  const fs::path good = dir / "grains.dump";
  write_text(good, std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz radius\n1 1 0 0 0 0 0 0 0.1\n2 1 0.15 0 0 0 0 0 0.1\n");
  const fs::path local = dir / "contacts.dump";
  write_text(local, "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n-0.5 0.5\n"
                    "ITEM: ENTRIES c_pp[1] c_pp[2] c_pl[1] c_pl[2] c_pl[3]\n1 2 0.15 -3 0\n");
  expect_input_error([&] { open_snapshots(good.string(), local.string()); }, {local.string(), "'c_pl[4]'"});
}

TEST(LammpsDump, CutShortAndMalformedDumpsAreRefused) {
  ScratchDir dir;
  const fs::path cut = dir / "cut.dump";
  write_text(cut, std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz radius\n1 1 0 0 0 0 0 0 0.1\n");
  expect_input_error([&] { open_snapshots(cut.string()); }, {cut.string(), "cut short"});
  const fs::path bad = dir / "bad.dump";
  write_text(bad, std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz radius\n1 1 0 0 0 0 0 0 0.1\n2 1 0 zero 0 0 0 0 0.1\n");
  // (the first frame is read at open: it is the displacements' reference)
  expect_input_error([&] { open_snapshots(bad.string()); }, {bad.string(), "line 11"});
  const fs::path unmatched = dir / "other_steps.dump";
  write_text(unmatched, "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ENTRIES\n0\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n-0.5 0.5\n"
                        "ITEM: ENTRIES c_pp[1] c_pp[2] c_pl[1] c_pl[2] c_pl[3] c_pl[4]\n");
  expect_input_error([&] { open_snapshots(bad.string(), unmatched.string()); }, {unmatched.string(), "no timestep in common"});
  // numbers a 64-bit integer cannot hold (fuzzing found them cast regardless: undefined)
  const fs::path huge_step = dir / "huge_step.dump";
  write_text(huge_step, "ITEM: TIMESTEP\n1e47\nITEM: NUMBER OF ATOMS\n0\n");
  expect_input_error([&] { open_snapshots(huge_step.string()); }, {huge_step.string(), "line 2", "timestep", "whole number"});
  const fs::path huge_rows = dir / "huge_rows.dump";
  write_text(huge_rows, "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1e30\n");
  expect_input_error([&] { open_snapshots(huge_rows.string()); }, {huge_rows.string(), "line 4", "row count", "whole number"});
  const fs::path huge_id = dir / "huge_id.dump";
  write_text(huge_id, std::string(kCustomHeader) + "ITEM: ATOMS id type x y z vx vy vz radius\n1.7e103 1 0 0 0 0 0 0 0.1\n2 1 0.15 0 0 0 0 0 0.1\n");
  expect_input_error([&] { open_snapshots(huge_id.string()); }, {huge_id.string(), "atom id", "positive integer"});
}
