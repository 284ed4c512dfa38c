// `crater render` with bad options or a malformed input: exit status 2 and one line naming
// the option or the file, before any work.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "unfinished_video.hpp"

namespace {
struct Result {
  int status = -1;
  std::string output;
};
Result run(const std::string& args) {
  Result r;
  FILE* p = popen((std::string(CRATER_BINARY) + " render " + args + " 2>&1").c_str(), "r");
  std::array<char, 512> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}
}  // namespace

TEST(RenderCommand, BadOptionsExitWithStatus2AndOneLine) {
  // A run directory that is never read: the options fail first.
  const auto dir = std::filesystem::temp_directory_path() / ("crater-render-cmd-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.h5") << "";
  const std::string run_dir = dir.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {run_dir + " --view chains -o /tmp/x.mp4", "--view"},
      {run_dir + " --size 1921x1080 -o /tmp/x.mp4", "--size"},
      {run_dir + " -o /proc/x.mp4", "-o"}};
  for (const auto& [args, option] : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_EQ(lines(r.output), 1) << args << ": " << r.output;
    EXPECT_NE(r.output.find("error: " + option), std::string::npos) << args << ": " << r.output;
  }
  std::filesystem::remove_all(dir);
}

TEST(RenderCommand, AViewTheInputCannotFeedStopsBeforeAnyFrame) {
  // A LAMMPS dump custom without --local-dump has no contacts: force chains would be an
  // empty picture. Exit 2, one line naming the view and the fix, no video.
  const auto dir = std::filesystem::temp_directory_path() / ("crater-render-fields-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "atoms.dump") << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n"
                                       "-0.5 0.5\nITEM: ATOMS id type x y z vx vy vz radius\n"
                                       "1 1 0.3 0.1 0 0 0 0 0.1\n2 1 0.5 0.1 0 0 0 0 0.1\n";
  const std::string out = (dir / "chains.mp4").string();
  const Result r = run((dir / "atoms.dump").string() + " --view force-chains -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("--view force-chains needs the contacts"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--local-dump"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(crater::test::unfinished_video_left(out));
  std::filesystem::remove_all(dir);
}

TEST(RenderCommand, AMalformedArchiveGetsOneLineAndNothingAfter) {
  // A run.h5 on which HDF5 1.10.8 loses objects inside itself (found by fuzzing): HDF5's own
  // shutdown at exit added "HDF5: infinite loop closing library" and a line of codes.
  const std::string file = std::string(CRATER_SOURCE_DIR) + "/tests/fuzz/corpus/run_archive/leak_hdf5_error_path.h5";
  const Result r = run(file + " --view force-chains -o /tmp/crater-render-malformed.mp4");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.find("HDF5"), std::string::npos) << r.output;
}
