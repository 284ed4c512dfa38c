// Checkpoints: bitwise round trip in 2D and 3D; truncated, corrupted, foreign files and a
// wrong bed hash are refused with one line naming the file; no temporary is left behind.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "sim/checkpoint_state.hpp"
#include "sim/brick_share.hpp"
#include "sim/scene.hpp"
#include "tests/io/expect_input_error.hpp"
#include "tests/io/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace crater;
using crater::testing::ScratchDir;
using crater::testing::expect_input_error;

namespace {

CheckpointState make_state(int dimension, std::size_t n, std::size_t h) {
  std::mt19937_64 rng(42 + dimension);
  std::normal_distribution<double> x(0.0, 1.0);
  const std::size_t spin = dimension == 2 ? 1 : 3, dim = static_cast<std::size_t>(dimension);
  CheckpointState s;
  s.dimension = dimension;
  s.step = 123456789012;
  s.time = 0.1234567890123;
  for (std::size_t i = 0; i < n; ++i) {
    s.id.push_back(static_cast<std::int64_t>(i) * 7 + 1);
    s.kind.push_back(i == n - 1 ? 1 : 0);
    s.radius.push_back(0.1 + 0.04 * static_cast<double>(i % 2));
    s.mass.push_back(0.133 * (1 + x(rng) * 1e-3));
    for (std::size_t a = 0; a < dim; ++a) {
      s.position.push_back(x(rng));
      s.velocity.push_back(x(rng));
      s.reference_position.push_back(x(rng));
      s.force.push_back(1e3 * x(rng));
    }
    for (std::size_t a = 0; a < spin; ++a) {
      s.omega.push_back(x(rng));
      s.torque.push_back(10 * x(rng));
    }
  }
  // Values that only a bitwise copy keeps.
  s.velocity[0] = -0.0;
  s.velocity[1] = std::numeric_limits<double>::denorm_min();
  s.position[0] = std::nextafter(1.0, 2.0);
  for (std::size_t c = 0; c < h; ++c) {
    s.history_id_i.push_back(s.id[c % n]);
    s.history_id_j.push_back(c % 5 == 0 ? -1 : s.id[(c + 1) % n]);
    for (std::size_t a = 0; a < dim; ++a) s.history_shear.push_back(1e-6 * x(rng));
  }
  s.ledger = {1.5, 2.25, -3.0, 1e-300, 0.0, 7.0, 8.0, 9.0};
  // format 2: images, dissipation, pending dashpot work, records, a run's progress
  for (std::size_t i = 0; i < n * dim; ++i) s.image.push_back(static_cast<std::int32_t>(i % 7) - 3);
  for (std::size_t i = 0; i < n; ++i) s.dissipated.push_back(std::fabs(x(rng)));
  for (std::size_t c = 0; c < h / 2; ++c) {
    s.damping_id_i.push_back(s.history_id_i[c]);
    s.damping_id_j.push_back(s.history_id_j[c]);
    s.damping_pending.push_back(1e-9 * x(rng));
  }
  s.has_records = true;
  s.peak_force = 1234.5;
  s.peak_time = 0.0125;
  s.lowest = -0.0;
  s.overlap_fraction = 0.0375;
  s.overlap_step = 99;
  s.overlap_id_i = 8;
  s.overlap_id_j = -1;
  s.run.present = true;
  s.run.crater_version = "crater 0.1.0, executable 0123456789abcdef";
  s.run.scene_path = "scenes/x.toml";
  s.run.start_step = 1000;
  s.run.start_time = 0;
  s.run.slow_since = -1;
  s.run.energy_initial = 2350.5511489;
  s.run.surface_height = 2.75;
  s.run.sink_marks = {0, 3, 0};
  s.scene_text = "[scene]\ndimension = " + std::to_string(dimension) + "\n";
  s.bed_hash = "9f86d081884c7d65";
  s.derived_text = "dt  1e-05 s\n";
  return s;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void expect_same_state(const CheckpointState& a, const CheckpointState& b) {
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(bitwise_equal({a.time}, {b.time}));
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_TRUE(bitwise_equal(a.radius, b.radius));
  EXPECT_TRUE(bitwise_equal(a.mass, b.mass));
  EXPECT_TRUE(bitwise_equal(a.position, b.position));
  EXPECT_TRUE(bitwise_equal(a.velocity, b.velocity));
  EXPECT_TRUE(bitwise_equal(a.omega, b.omega));
  EXPECT_TRUE(bitwise_equal(a.force, b.force));
  EXPECT_TRUE(bitwise_equal(a.torque, b.torque));
  EXPECT_TRUE(bitwise_equal(a.reference_position, b.reference_position));
  EXPECT_EQ(a.history_id_i, b.history_id_i);
  EXPECT_EQ(a.history_id_j, b.history_id_j);
  EXPECT_TRUE(bitwise_equal(a.history_shear, b.history_shear));
  EXPECT_TRUE(bitwise_equal(a.ledger, b.ledger));
  EXPECT_EQ(a.scene_text, b.scene_text);
  EXPECT_EQ(a.bed_hash, b.bed_hash);
  EXPECT_EQ(a.derived_text, b.derived_text);
  EXPECT_EQ(a.image, b.image);
  EXPECT_TRUE(bitwise_equal(a.dissipated, b.dissipated));
  EXPECT_EQ(a.damping_id_i, b.damping_id_i);
  EXPECT_EQ(a.damping_id_j, b.damping_id_j);
  EXPECT_TRUE(bitwise_equal(a.damping_pending, b.damping_pending));
  EXPECT_EQ(a.has_records, b.has_records);
  EXPECT_TRUE(bitwise_equal({a.peak_force, a.peak_time, a.lowest, a.overlap_fraction},
                            {b.peak_force, b.peak_time, b.lowest, b.overlap_fraction}));
  EXPECT_EQ(a.overlap_step, b.overlap_step);
  EXPECT_EQ(a.overlap_id_i, b.overlap_id_i);
  EXPECT_EQ(a.overlap_id_j, b.overlap_id_j);
  EXPECT_EQ(a.run.present, b.run.present);
  EXPECT_EQ(a.run.crater_version, b.run.crater_version);
  EXPECT_EQ(a.run.scene_path, b.run.scene_path);
  EXPECT_EQ(a.run.start_step, b.run.start_step);
  EXPECT_TRUE(bitwise_equal({a.run.start_time, a.run.slow_since, a.run.energy_initial, a.run.surface_height},
                            {b.run.start_time, b.run.slow_since, b.run.energy_initial, b.run.surface_height}));
  EXPECT_EQ(a.run.sink_marks, b.run.sink_marks);
}

}  // namespace

TEST(Checkpoint, RoundTripIsBitwise2D) {
  ScratchDir dir;
  const auto state = make_state(2, 3000, 6000);
  write_checkpoint(dir / "bed.h5", state);
  expect_same_state(read_checkpoint(dir / "bed.h5", state.bed_hash), state);
  // Only the checkpoint itself is left: the temporary was renamed.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(Checkpoint, RoundTripIsBitwise3DWithoutReference) {
  ScratchDir dir;
  auto state = make_state(3, 2000, 5000);
  state.reference_position.clear();
  write_checkpoint(dir / "bed.h5", state);
  expect_same_state(read_checkpoint(dir / "bed.h5"), state);
}

TEST(Checkpoint, EmptyStateRoundTrips) {
  ScratchDir dir;
  CheckpointState empty;
  write_checkpoint(dir / "empty.h5", empty);
  expect_same_state(read_checkpoint(dir / "empty.h5"), empty);
}

TEST(Checkpoint, OverwritesAtomically) {
  ScratchDir dir;
  write_checkpoint(dir / "bed.h5", make_state(2, 10, 10));
  const auto bigger = make_state(2, 500, 800);
  write_checkpoint(dir / "bed.h5", bigger);
  expect_same_state(read_checkpoint(dir / "bed.h5"), bigger);
}

TEST(Checkpoint, WrongHashIsRefused) {
  ScratchDir dir;
  const std::string path = dir / "bed.h5";
  write_checkpoint(path, make_state(2, 100, 100));
  expect_input_error([&] { read_checkpoint(path, "0000000000000000"); }, {path, "bed hash"});
}

TEST(Checkpoint, TruncatedFileIsRefused) {
  ScratchDir dir;
  const std::string path = dir / "bed.h5";
  write_checkpoint(path, make_state(2, 3000, 3000));
  fs::resize_file(path, fs::file_size(path) * 2 / 3);
  expect_input_error([&] { read_checkpoint(path); }, {path, "truncated"});
}

TEST(Checkpoint, CorruptedChunkIsRefused) {
  ScratchDir dir;
  const std::string path = dir / "bed.h5";
  write_checkpoint(path, make_state(2, 3000, 3000));
  // Find where the position data lies and flip a byte in it.
  haddr_t offset = 0;
  hsize_t size = 0;
  {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t set = H5Dopen2(file, "position", H5P_DEFAULT);
    hsize_t coords[2] = {0, 0};
    unsigned mask = 0;
    hid_t space = H5Dget_space(set);
    ASSERT_GE(H5Dget_chunk_info(set, space, 0, coords, &mask, &offset, &size), 0);
    H5Sclose(space);
    H5Dclose(set);
    H5Fclose(file);
  }
  ASSERT_GT(size, 16u);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(offset + size / 2));
  char byte = 0;
  f.read(&byte, 1);
  byte = static_cast<char>(byte ^ 0x5a);
  f.seekp(static_cast<std::streamoff>(offset + size / 2));
  f.write(&byte, 1);
  f.close();
  // the seal sees it first; without the seal, the chunk's Fletcher32 checksum would
  expect_input_error([&] { read_checkpoint(path); }, {path, "corrupt checkpoint"});
}

// Any byte changed after the checkpoint was written, metadata included (which HDF5 does not
// checksum), is refused by the seal of its first 512 bytes; so is a seal removed.
TEST(Checkpoint, SealRefusesAnyChangedByte) {
  ScratchDir dir;
  const std::string path = dir / "bed.h5";
  write_checkpoint(path, make_state(3, 50, 40));
  const auto size = fs::file_size(path);
  ASSERT_GT(size, 2048u);
  auto flip = [&](std::uintmax_t at) {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(at));
    char byte = 0;
    f.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x01);
    f.seekp(static_cast<std::streamoff>(at));
    f.write(&byte, 1);
  };
  for (const std::uintmax_t at : {std::uintmax_t{600}, size / 3, size / 2, size - 1}) {
    flip(at);
    expect_input_error([&] { read_checkpoint(path); }, {path, "corrupt checkpoint"});
    flip(at);
  }
  expect_same_state(read_checkpoint(path), make_state(3, 50, 40));  // flipped back: whole again
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    const std::string zeros(512, '\0');
    f.write(zeros.data(), 512);
  }
  expect_input_error([&] { read_checkpoint(path); }, {path, "without its seal"});
}

TEST(Checkpoint, ForeignFilesAreRefused) {
  ScratchDir dir;
  const std::string text = dir / "bed.txt";
  std::ofstream(text) << "not hdf5\n";
  expect_input_error([&] { read_checkpoint(text); }, {text, "HDF5"});
  expect_input_error([&] { read_checkpoint(dir / "none.h5"); }, {(dir / "none.h5").string(), "no such"});
  // An HDF5 file that is not a checkpoint.
  const std::string other = dir / "other.h5";
  H5Fclose(H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  expect_input_error([&] { read_checkpoint(other); }, {other, "not a crater checkpoint"});
}

TEST(Checkpoint, InconsistentStateIsNotWritten) {
  ScratchDir dir;
  auto state = make_state(3, 10, 10);
  state.velocity.pop_back();
  EXPECT_THROW(write_checkpoint(dir / "bad.h5", state), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "bad.h5"));
}

// A slab's part of a checkpoint read one chunk at a time (read_checkpoint_part) is what
// BrickShare::keep leaves of the whole: every row and history, bit for bit, over several
// chunks (70000 particles: 2 chunks of positions), in 2D and 3D, for each of 3 slabs.
TEST(Checkpoint, APartReadChunkByChunkIsTheShareOfTheWhole) {
  ScratchDir dir;
  for (int dimension : {2, 3}) {
    auto state = make_state(dimension, 70000, 140000);
    const std::size_t grains = state.id.size() - 1;
    for (std::size_t i = 0; i < grains * static_cast<std::size_t>(dimension); ++i) state.list_position.push_back(state.position[i] + 1e-3);
    for (std::size_t c = 0; c < 10; ++c) {  // the intruder's contacts, and its own with the wall
      state.history_id_i.push_back(state.id[c * 97]);
      state.history_id_j.push_back(state.id.back());
      for (int a = 0; a < dimension; ++a) state.history_shear.push_back(1e-7 * static_cast<double>(c));
    }
    state.history_id_i.push_back(state.id.back());
    state.history_id_j.push_back(-2);
    for (int a = 0; a < dimension; ++a) state.history_shear.push_back(2e-7);
    const fs::path path = dir / ("bed" + std::to_string(dimension) + ".h5");
    write_checkpoint(path, state);
    EXPECT_DOUBLE_EQ(checkpoint_max_grain_radius(path), 0.14);
    for (int rank = 0; rank < 3; ++rank) {
      SCOPED_TRACE("slab " + std::to_string(rank) + " of 3, " + std::to_string(dimension) + "D");
      BrickGeometry slabs;  // 3 slabs along x over [-3, 3), periodic (the positions are N(0, 1))
      slabs.lo[0] = -3.0;
      slabs.hi[0] = 3.0;
      slabs.periodic[0] = true;
      slabs.n[0] = 3;
      const BrickShare share(slabs, rank, 0.34);
      const CheckpointState part = read_checkpoint_part(path, state.bed_hash, [&](double x, double y) { return share.holds(x, y); });
      CheckpointState whole = read_checkpoint(path, state.bed_hash);
      share.keep(whole);
      EXPECT_GT(part.id.size(), 1000u);
      EXPECT_LT(part.id.size(), 70000u) << "a part";
      expect_same_state(part, whole);
      EXPECT_EQ(part.sort_cell, whole.sort_cell);
      EXPECT_TRUE(bitwise_equal(part.list_position, whole.list_position));
      EXPECT_GT(std::count(part.history_id_j.begin(), part.history_id_j.end(), -2), 0) << "the intruder's with the wall";
    }
  }
}
