// run.h5: written by Hdf5ArchiveSink, read back with the HDF5 library (directly and
// through Hdf5ArchiveSource); survives SIGKILL; a truncated copy is refused in one line.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include "bench/synthetic_frame.hpp"
#include "io/hdf5_archive_sink.hpp"
#include "io/hdf5_archive_source.hpp"
#include "io/snapshot_source.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"
#include "tests/io/frame_compare.hpp"
#include "tests/io/expect_input_error.hpp"
#include "tests/io/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace crater;
using crater::testing::ScratchDir;
using crater::testing::expect_input_error;

extern char** environ;

namespace {

constexpr const char* kScene = CRATER_SOURCE_DIR "/scenes/demo_2d_1000.toml";

void write_archive(const std::string& path, int frames, int dimension, std::int64_t grains) {
  Scene scene = load_scene(kScene);
  DerivedParameters derived = derive_parameters(scene);
  Hdf5ArchiveSink sink(100, path);
  sink.begin(RunInfo{&scene, &derived, ""});
  for (int f = 0; f < frames; ++f) sink.write(make_synthetic_frame(dimension, grains, f, 100 * f));
  sink.end();
}

// Reads a double dataset with the plain HDF5 C API, as an outside user would.
std::vector<double> read_doubles(hid_t file, const char* name, hsize_t* dims) {
  hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(set, 0) << name;
  hid_t space = H5Dget_space(set);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  std::vector<double> v(H5Sget_simple_extent_npoints(space));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

}  // namespace

TEST(Hdf5Archive, PlainHdf5ReadsFramesAttributesAndFilters) {
  ScratchDir dir;
  const std::string path = dir / "run.h5";
  write_archive(path, 3, 2, 1000);
  const Snapshot expected = make_synthetic_frame(2, 1000, 2, 200);

  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hsize_t dims[2] = {0, 0};
  const auto position = read_doubles(file, "/frames/000002/position", dims);
  EXPECT_EQ(dims[0], expected.particle_count());
  EXPECT_EQ(dims[1], 3u);
  EXPECT_EQ(position, expected.position);
  const auto fn = read_doubles(file, "/frames/000002/force_normal", dims);
  EXPECT_EQ(dims[0], expected.contact_count());
  EXPECT_EQ(fn, expected.force_normal);

  // Chunked with shuffle + deflate.
  hid_t set = H5Dopen2(file, "/frames/000002/velocity", H5P_DEFAULT);
  hid_t plist = H5Dget_create_plist(set);
  EXPECT_EQ(H5Pget_layout(plist), H5D_CHUNKED);
  bool deflate = false;
  for (int k = 0; k < H5Pget_nfilters(plist); ++k) {
    unsigned flags = 0;
    size_t nelmts = 0;
    char fname[64];
    unsigned filter_config = 0;
    if (H5Pget_filter2(plist, k, &flags, &nelmts, nullptr, sizeof fname, fname, &filter_config) == H5Z_FILTER_DEFLATE) deflate = true;
  }
  EXPECT_TRUE(deflate);
  H5Pclose(plist);
  H5Dclose(set);

  // Frame attributes.
  hid_t g = H5Gopen2(file, "/frames/000002", H5P_DEFAULT);
  std::int64_t step = 0;
  double time = 0;
  hid_t a = H5Aopen(g, "step", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_INT64, &step);
  H5Aclose(a);
  a = H5Aopen(g, "time", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &time);
  H5Aclose(a);
  EXPECT_EQ(step, 200);
  EXPECT_EQ(time, expected.time);
  H5Gclose(g);

  // Root attributes: the scene and each derived parameter.
  const DerivedParameters derived = derive_parameters(load_scene(kScene));
  double v_a = 0;
  a = H5Aopen(file, "v_a", H5P_DEFAULT);
  ASSERT_GE(a, 0);
  H5Aread(a, H5T_NATIVE_DOUBLE, &v_a);
  H5Aclose(a);
  EXPECT_EQ(v_a, derived.v_a);
  EXPECT_GT(H5Aexists(file, "scene_toml"), 0);
  EXPECT_GT(H5Aexists(file, "derived_parameters"), 0);
  H5Fclose(file);
}

TEST(Hdf5Archive, SourceRoundTripIsBitwise) {
  ScratchDir dir;
  const std::string path = dir / "run.h5";
  write_archive(path, 4, 3, 2000);
  Hdf5ArchiveSource source(path);
  ASSERT_EQ(source.frame_count(), 4u);
  for (int f = 0; f < 4; ++f) crater::testing::expect_same_frame(source.read(f), make_synthetic_frame(3, 2000, f, 100 * f));

  const Scene scene = load_scene(kScene);
  EXPECT_EQ(source.scene_text().rfind(scene.source_text, 0), 0u);
  EXPECT_NE(source.scene_text().find("# V_a"), std::string::npos);
  ASSERT_TRUE(source.has_derived());
  const DerivedParameters expected = derive_parameters(scene), read = source.derived();
  EXPECT_EQ(read.v_a, expected.v_a);
  EXPECT_EQ(read.dt, expected.dt);
  EXPECT_EQ(read.grain_mass, expected.grain_mass);
  EXPECT_EQ(read.grain_count, expected.grain_count);
  EXPECT_EQ(read.has_intruder, expected.has_intruder);

  // The same through open_snapshots, given the run directory.
  auto opened = open_snapshots(dir.path().string());
  EXPECT_EQ(opened->frame_count(), 4u);
}

// Chunks compressed by crater (ParallelChunkWriter) must decode with HDF5's own filters:
// many small chunks, edge chunks partly filled, every element size, levels 1 and 9.
TEST(Hdf5Archive, ManyChunksAndEdgeChunksDecode) {
  ScratchDir dir;
  const Snapshot frame = make_synthetic_frame(3, 2000, 3, 300);
  for (int level : {1, 9}) {
    const std::string path = dir / ("chunks" + std::to_string(level) + ".h5");
    hdf5::DatasetOptions options;
    options.chunk_bytes = 1000;   // 41 rows of 3 doubles: 2000 grains end in a partial chunk
    options.deflate_level = level;
    {
      Hdf5ArchiveSink sink(1, path, options);
      sink.write(frame);
    }
    Hdf5ArchiveSource source(path);
    crater::testing::expect_same_frame(source.read(0), frame);
  }
}

TEST(Hdf5Archive, EmptyFrameAndMissingFieldsRoundTrip) {
  ScratchDir dir;
  const std::string path = dir / "run.h5";
  Snapshot bare = make_synthetic_frame(2, 300, 1);
  bare.velocity.clear();
  bare.omega.clear();
  bare.displacement.clear();
  bare.dissipated.clear();
  Snapshot empty;
  {
    Hdf5ArchiveSink sink(1, path);
    sink.write(bare);
    sink.write(empty);
  }
  Hdf5ArchiveSource source(path);
  ASSERT_EQ(source.frame_count(), 2u);
  crater::testing::expect_same_frame(source.read(0), bare);
  crater::testing::expect_same_frame(source.read(1), empty);
  EXPECT_FALSE(source.has_derived());
}

// The writer is killed with SIGKILL at some point inside a later frame; every frame it
// reported complete must open and match.
TEST(Hdf5Archive, SurvivesSigkillWithEveryCompletedFrame) {
  ScratchDir dir;
  constexpr long kGrains = 20000;
  for (int delay_ms : {0, 3, 11, 29}) {
    const std::string path = dir / ("killed_" + std::to_string(delay_ms) + ".h5");
    int out[2];
    ASSERT_EQ(pipe(out), 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    const std::string grains = std::to_string(kGrains);
    char* argv[] = {const_cast<char*>(ARCHIVE_KILL_HELPER), const_cast<char*>(path.c_str()),
                    const_cast<char*>(grains.c_str()), nullptr};
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, ARCHIVE_KILL_HELPER, &actions, nullptr, argv, environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    FILE* lines = fdopen(out[0], "r");
    long last_reported = -1;
    char line[64];
    while (last_reported < 2 && std::fgets(line, sizeof line, lines)) last_reported = std::atol(line);
    ASSERT_EQ(last_reported, 2) << "helper stopped early";
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    // Frames it reported between our last read and the kill count too.
    while (std::fgets(line, sizeof line, lines)) last_reported = std::atol(line);
    std::fclose(lines);
    ASSERT_TRUE(WIFSIGNALED(status));

    Hdf5ArchiveSource source(path);  // opens with the HDF5 library
    EXPECT_GE(static_cast<long>(source.frame_count()), last_reported + 1) << "delay " << delay_ms << " ms";
    EXPECT_LE(static_cast<long>(source.frame_count()), last_reported + 2);
    for (std::size_t f = 0; f < source.frame_count(); ++f)
      crater::testing::expect_same_frame(source.read(f), make_synthetic_frame(2, kGrains, f, 100 * static_cast<std::int64_t>(f)));
  }
}

TEST(Hdf5Archive, TruncatedCopyIsRefusedInOneLine) {
  ScratchDir dir;
  const std::string path = dir / "run.h5", cut = dir / "cut.h5";
  write_archive(path, 3, 2, 2000);
  fs::copy_file(path, cut);
  fs::resize_file(cut, fs::file_size(path) / 2);
  expect_input_error([&] { Hdf5ArchiveSource source(cut); }, {cut, "truncated"});
}

TEST(Hdf5Archive, NotAnArchiveIsRefused) {
  ScratchDir dir;
  const std::string text = dir / "notes.h5";
  { std::FILE* f = std::fopen(text.c_str(), "w"); std::fputs("hello\n", f); std::fclose(f); }
  EXPECT_THROW(Hdf5ArchiveSource{text}, InputError);
  EXPECT_THROW(open_snapshots((dir / "missing").string()), InputError);
}
