// SIGTERM (a batch system's time limit) and SIGINT (Ctrl-C) stop `crater run` between two
// steps: exit status 128 + signal, FAILED and the log say so, no summary.csv, and every
// output is closed at that step (the in-situ mp4 readable with the frames rendered, the
// CSV series ending on a whole row).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "tests/read_text.hpp"
#include "tests/render/ffprobe.hpp"

namespace fs = std::filesystem;

namespace {

// Starts crater run on a scene that would run for hours, waits until the impact has begun
// (the log says the intruder is launched) and a little more, sends sig, returns the exit
// status (-1 if crater did not exit normally).
int run_and_signal(const fs::path& dir, int sig) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  scene += "\n[time]\nsteps = 1000000000\n\n[[video]]\nview = \"force-chains\"\ninterval = 500\nwidth = 64\nheight = 64\n";
  std::ofstream(dir / "long.toml") << scene;
  const std::string cache = (dir / "cache").string();
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("CRATER_BED_CACHE", cache.c_str(), 1);
    unsetenv("DISPLAY");
    const std::string out = (dir / "err.txt").string();
    if (!freopen(out.c_str(), "w", stderr)) _exit(126);
    execl(CRATER_BINARY, CRATER_BINARY, "run", (dir / "long.toml").c_str(), "-o", (dir / "run").c_str(), "-q",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (crater::test::read_text(dir / "run" / "log.txt").find("launched at") == std::string::npos) {
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) return -1;  // ended before the impact began
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(120)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, sig);
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string last_line(const std::string& text) {
  if (text.empty() || text.back() != '\n') return "(no final newline)";
  const auto from = text.rfind('\n', text.size() - 2);
  return text.substr(from == std::string::npos ? 0 : from + 1);
}

}  // namespace

TEST(Interrupt, SigtermStopsBetweenStepsWithEveryOutputClosed) {
  const fs::path dir = fs::temp_directory_path() / "crater_interrupt_test";
  const int status = run_and_signal(dir, SIGTERM);
  const std::string err = crater::test::read_text(dir / "err.txt");
  ASSERT_EQ(status, 128 + SIGTERM) << err;
  EXPECT_NE(err.find("interrupted by SIGTERM at step"), std::string::npos) << err;
  EXPECT_NE(crater::test::read_text(dir / "run" / "FAILED").find("interrupted by SIGTERM"), std::string::npos);
  EXPECT_NE(crater::test::read_text(dir / "run" / "log.txt").find("run stopped: interrupted by SIGTERM"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.csv")) << "a stopped run must not look complete";
  // the series end on a whole row of 14 columns
  const std::string row = last_line(crater::test::read_text(dir / "run" / "intruder.csv"));
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), 13) << row;
  // the video is finished: ffprobe counts its frames (at least the one at the launch)
  const fs::path mp4 = dir / "run" / "videos" / "force-chains.mp4";
  const auto video = crater::test::ffprobe(mp4.string());
  ASSERT_TRUE(video.count("nb_read_frames")) << "ffprobe cannot read " << mp4;
  EXPECT_GE(std::stoi(video.at("nb_read_frames")), 2);
}

TEST(Interrupt, SigintExitsWith130) {
  const fs::path dir = fs::temp_directory_path() / "crater_interrupt_sigint_test";
  const int status = run_and_signal(dir, SIGINT);
  const std::string err = crater::test::read_text(dir / "err.txt");
  EXPECT_EQ(status, 128 + SIGINT) << err;
  EXPECT_NE(err.find("interrupted by SIGINT"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "run" / "FAILED"));
}
