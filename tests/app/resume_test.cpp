// crater run --resume: a run killed (SIGKILL) at a random step after its first checkpoint,
// or stopped by SIGTERM at a random step, and resumed, leaves intruder.csv, wall.csv,
// energy.csv, run.h5 and every VTU frame byte for byte as an uninterrupted run does, and
// its in-situ video whole, with every frame; crater sweep --resume likewise; a resume that
// cannot continue the run exactly is refused with one line saying why.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/read_text.hpp"
#include "tests/render/ffprobe.hpp"

namespace fs = std::filesystem;

namespace {

std::string binary_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The small 2D bed with every output the run writes: the series every 20 steps, run.h5 and
// vtu/ every 100, a 64 x 64 video every 100, a checkpoint every `checkpoint` steps.
fs::path write_scene(const fs::path& dir, int checkpoint) {
  fs::create_directories(dir);
  std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  scene += "hdf5_interval = 100\nvtu_interval = 100\ncheckpoint_interval = " + std::to_string(checkpoint) +
           "\n\n[[video]]\nview = \"force-chains\"\ninterval = 100\nwidth = 64\nheight = 64\n";
  const fs::path path = dir / "scene.toml";
  std::ofstream(path) << scene;
  return path;
}

struct Result {
  int status = -1;   // exit status, or -1 when killed by a signal
  std::string err;   // stderr
};

// crater ARGS with the test's bed cache, stderr to a file, in directory cwd (default: the
// test's); returns its pid.
pid_t start(const fs::path& dir, const std::vector<std::string>& args, const std::string& binary = CRATER_BINARY,
            const fs::path& cwd = {}) {
  std::fflush(nullptr);  // what the test printed, not again from the child
  const pid_t pid = fork();
  if (pid == 0) {
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    setenv("CRATER_BED_CACHE", (dir / "cache").c_str(), 1);
    unsetenv("DISPLAY");
    if (!freopen((dir / "err.txt").c_str(), "w", stderr)) _exit(126);
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

Result wait_for(const fs::path& dir, pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, crater::test::read_text(dir / "err.txt")};
}

Result run(const fs::path& dir, const std::vector<std::string>& args, const std::string& binary = CRATER_BINARY,
           const fs::path& cwd = {}) {
  return wait_for(dir, start(dir, args, binary, cwd));
}

// Starts `crater run SCENE -o RUN`, waits until its first checkpoint is on disk (or, with
// after_checkpoint false, until the intruder is launched), then a random 0.1 to 1.1 s more,
// and sends sig. Whether the run was still running then: a run that ended first makes the
// caller try again.
bool run_and_stop(const fs::path& dir, const fs::path& scene, const fs::path& out, int sig, bool after_checkpoint) {
  fs::remove_all(out);
  const pid_t pid = start(dir, {"run", scene.string(), "-o", out.string(), "-q"});
  const auto began = std::chrono::steady_clock::now();
  for (;;) {
    const bool ready = after_checkpoint ? fs::exists(out / "checkpoint.h5")
                                        : crater::test::read_text(out / "log.txt").find("launched at") != std::string::npos;
    if (ready) break;
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() - began > std::chrono::seconds(180)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  static std::mt19937 rng(std::random_device{}());
  const int ms = std::uniform_int_distribution<int>(100, 1100)(rng);
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
  kill(pid, sig);
  const Result r = wait_for(dir, pid);
  std::printf("  %s after %d ms: exit %d, %s", sig == SIGKILL ? "SIGKILL" : "SIGTERM", ms, r.status,
              crater::test::read_text(out / "FAILED").c_str());
  return !fs::exists(out / "summary.csv");
}

// The decoded frames of a video, one MD5 each (ffmpeg's framemd5).
std::vector<std::string> frame_hashes(const fs::path& mp4) {
  std::vector<std::string> out;
  FILE* p = popen(("ffmpeg -v error -i '" + mp4.string() + "' -f framemd5 - 2>/dev/null").c_str(), "r");
  if (!p) return out;
  char line[512];
  while (std::fgets(line, sizeof line, p))
    if (line[0] != '#') {
      std::string l = line;
      out.push_back(l.substr(l.rfind(',') + 1));
    }
  pclose(p);
  return out;
}

// The smallest per-frame PSNR (dB) of video b against video a (ffmpeg's psnr filter), or
// -1 if it could not be measured.
double worst_psnr(const fs::path& a, const fs::path& b, const fs::path& stats) {
  const std::string cmd = "ffmpeg -v error -i '" + a.string() + "' -i '" + b.string() + "' -lavfi psnr=stats_file='" +
                          stats.string() + "' -f null - 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) return -1;
  std::ifstream in(stats);
  double worst = -1;
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("psnr_avg:");
    if (at == std::string::npos) continue;
    const std::string v = line.substr(at + 9, line.find(' ', at) - at - 9);
    const double db = v == "inf" ? 1e9 : std::stod(v);
    worst = worst < 0 ? db : std::min(worst, db);
  }
  return worst;
}

// Every output of the two run directories that must be byte for byte the same.
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  for (const char* f : {"intruder.csv", "wall.csv", "energy.csv", "run.h5", "vtu/run.pvd"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_TRUE(binary_bytes(a / f) == binary_bytes(b / f)) << f << " differs";
  }
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(a / "vtu")) {
    if (e.path().extension() != ".vtu") continue;
    ++frames;
    EXPECT_TRUE(binary_bytes(e.path()) == binary_bytes(b / "vtu" / e.path().filename())) << e.path().filename() << " differs";
  }
  std::size_t frames_b = 0;
  for (const auto& e : fs::directory_iterator(b / "vtu")) frames_b += e.path().extension() == ".vtu";
  EXPECT_EQ(frames, frames_b);
  EXPECT_GT(frames, 10u);
  // summary.csv: the same but for the computer time (its last column)
  const std::string sa = crater::test::read_text(a / "summary.csv"), sb = crater::test::read_text(b / "summary.csv");
  EXPECT_EQ(sa.substr(0, sa.rfind(',')), sb.substr(0, sb.rfind(',')));
  EXPECT_FALSE(fs::exists(b / "FAILED"));
  EXPECT_FALSE(fs::exists(b / "checkpoint.h5")) << "a finished run keeps no checkpoint";
  EXPECT_FALSE(fs::exists(b / "run.h5.resume"));
  EXPECT_FALSE(fs::exists(b / "videos" / "force-chains.mp4.segments"));
}

}  // namespace

TEST(Resume, AfterSigkillOrSigtermTheOutputsAreThoseOfAnUninterruptedRun) {
  const fs::path dir = fs::temp_directory_path() / "crater_resume_test";
  fs::remove_all(dir);
  const fs::path scene = write_scene(dir, 300);
  const Result whole = run(dir, {"run", scene.string(), "-o", (dir / "whole").string(), "-q"});
  ASSERT_EQ(whole.status, 0) << whole.err;
  const std::vector<std::string> whole_frames = frame_hashes(dir / "whole" / "videos" / "force-chains.mp4");
  ASSERT_GT(whole_frames.size(), 30u);

  // SIGKILL: nothing of the run is closed; the resume goes on from the last periodic
  // checkpoint, after dropping what was written since
  const fs::path killed = dir / "killed";
  bool stopped = false;
  for (int attempt = 0; attempt < 3 && !stopped; ++attempt) stopped = run_and_stop(dir, scene, killed, SIGKILL, true);
  ASSERT_TRUE(stopped) << "the run ended before it could be killed";
  ASSERT_TRUE(fs::exists(killed / "checkpoint.h5"));
  const Result resumed = run(dir, {"run", "--resume", killed.string(), "-q"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  expect_same_outputs(dir / "whole", killed);
  EXPECT_NE(crater::test::read_text(killed / "log.txt").find("resumed from"), std::string::npos);
  // the segments between checkpoints are the uninterrupted run's: the very same frames
  EXPECT_EQ(frame_hashes(killed / "videos" / "force-chains.mp4"), whole_frames);

  // SIGTERM: the run stops between two steps with a checkpoint there, at any step
  const fs::path stopped_run = dir / "sigterm";
  stopped = false;
  for (int attempt = 0; attempt < 3 && !stopped; ++attempt) stopped = run_and_stop(dir, scene, stopped_run, SIGTERM, false);
  ASSERT_TRUE(stopped) << "the run ended before SIGTERM";
  ASSERT_NE(crater::test::read_text(stopped_run / "FAILED").find("interrupted by SIGTERM"), std::string::npos);
  ASSERT_TRUE(fs::exists(stopped_run / "checkpoint.h5"));
  EXPECT_NE(crater::test::read_text(stopped_run / "log.txt").find("crater run --resume"), std::string::npos);
  // the stopped run's video is whole (the segments joined), as before resuming existed
  EXPECT_TRUE(crater::test::ffprobe((stopped_run / "videos" / "force-chains.mp4").string()).count("nb_read_frames"));
  const Result continued = run(dir, {"run", "--resume", stopped_run.string(), "-q"});
  ASSERT_EQ(continued.status, 0) << continued.err;
  expect_same_outputs(dir / "whole", stopped_run);
  // the video is continued: every frame there, in place; the frames around the stop are
  // encoded in another segment (x264 is lossy), so they match as pictures, not as bytes
  const auto video = crater::test::ffprobe((stopped_run / "videos" / "force-chains.mp4").string());
  ASSERT_TRUE(video.count("nb_read_frames"));
  EXPECT_EQ(std::stoul(video.at("nb_read_frames")), whole_frames.size());
  const double psnr = worst_psnr(dir / "whole" / "videos" / "force-chains.mp4", stopped_run / "videos" / "force-chains.mp4",
                                 dir / "psnr.txt");
  std::printf("  continued video: worst frame PSNR %.1f dB against the uninterrupted one\n", psnr);
  // (a frame shifted by one, or framed anew at the resume, measures below 26 dB here)
  EXPECT_GT(psnr, 30.0);
}

TEST(Resume, RefusedWithOneLineSayingWhy) {
  const fs::path dir = fs::temp_directory_path() / "crater_resume_refused_test";
  fs::remove_all(dir);
  const fs::path scene = write_scene(dir, 0);
  // a finished run
  ASSERT_EQ(run(dir, {"run", scene.string(), "-o", (dir / "finished").string(), "-q"}).status, 0);
  // a stopped one, with the checkpoint SIGTERM leaves
  bool stopped = false;
  for (int attempt = 0; attempt < 3 && !stopped; ++attempt) stopped = run_and_stop(dir, scene, dir / "stopped", SIGTERM, false);
  ASSERT_TRUE(stopped);
  auto copy_of_stopped = [&](const char* name) {
    fs::remove_all(dir / name);
    fs::copy(dir / "stopped", dir / name, fs::copy_options::recursive);
    return dir / name;
  };
  const fs::path edited = copy_of_stopped("edited");
  std::ofstream(edited / "scene.toml", std::ios::app) << "# changed\n";
  const fs::path corrupt = copy_of_stopped("corrupt");
  {
    std::string bytes = binary_bytes(corrupt / "checkpoint.h5");
    for (std::size_t k = bytes.size() / 2; k < bytes.size() / 2 + 16; ++k) bytes[k] = static_cast<char>(bytes[k] ^ 0x5a);
    std::ofstream(corrupt / "checkpoint.h5", std::ios::binary) << bytes;
  }
  const fs::path truncated = copy_of_stopped("truncated");
  fs::resize_file(truncated / "checkpoint.h5", 4000);
  const fs::path none = copy_of_stopped("none");
  fs::remove(none / "checkpoint.h5");
  const fs::path other_binary = copy_of_stopped("other_binary");
  // another build of crater: the same program with one byte more
  const fs::path binary = dir / "crater_other_build";
  fs::copy_file(CRATER_BINARY, binary, fs::copy_options::overwrite_existing);
  std::ofstream(binary, std::ios::app | std::ios::binary) << '\n';
  fs::permissions(binary, fs::perms::owner_all);
  const fs::path not_a_run = dir / "empty";
  fs::create_directories(not_a_run);

  struct Case {
    std::vector<std::string> args;
    std::string binary, expected;
  };
  const std::vector<Case> cases = {
      {{"run", "--resume", (dir / "finished").string()}, CRATER_BINARY, "the run finished"},
      {{"run", "--resume", edited.string()}, CRATER_BINARY, "written for another scene"},
      {{"run", "--resume", (dir / "stopped").string(), (dir / "finished" / "scene.toml").string() + ".x"}, CRATER_BINARY,
       "cannot read"},
      {{"run", "--resume", corrupt.string()}, CRATER_BINARY, "corrupt"},
      {{"run", "--resume", truncated.string()}, CRATER_BINARY, "truncated"},
      {{"run", "--resume", none.string()}, CRATER_BINARY, "stopped before its first checkpoint"},
      {{"run", "--resume", other_binary.string()}, binary.string(), "a run continues bitwise only on the binary that began it"},
      {{"run", "--resume", not_a_run.string()}, CRATER_BINARY, "not a run directory"},
      {{"run", "--resume", (dir / "stopped").string(), "-o", (dir / "x").string()}, CRATER_BINARY, "give no -o"},
      {{"sweep", "--resume", (dir / "stopped").string()}, CRATER_BINARY, "not a sweep directory"},
  };
  for (const Case& c : cases) {
    const std::string before = binary_bytes(c.args[2] + "/intruder.csv");
    const Result r = run(dir, c.args, c.binary);
    SCOPED_TRACE(c.args[2]);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_EQ(binary_bytes(c.args[2] + "/intruder.csv"), before) << "a refused resume writes nothing";
  }
  // and the stopped run, untouched by the refusals, resumes
  const Result ok = run(dir, {"run", "--resume", (dir / "stopped").string(), "-q"});
  EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(Resume, SweepKeepsFinishedRunsAndContinuesTheKilledOne) {
  const fs::path dir = fs::temp_directory_path() / "crater_resume_sweep_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  scene += "hdf5_interval = 200\ncheckpoint_interval = 400\n";
  std::ofstream(dir / "sweep.toml") << scene;
  const std::vector<std::string> args = {"sweep", (dir / "sweep.toml").string(), "--v0-over-va", "0.02,0.03,0.04", "--jobs", "1"};
  auto with_output = [&](const char* name) {
    std::vector<std::string> a = args;
    a.push_back("-o");
    a.push_back((dir / name).string());
    return a;
  };
  ASSERT_EQ(run(dir, with_output("whole")).status, 0);
  // killed once the second run has checkpointed
  const fs::path second = dir / "killed" / "v0va_0.0300";
  bool killed = false;
  for (int attempt = 0; attempt < 3 && !killed; ++attempt) {
    fs::remove_all(dir / "killed");
    const pid_t pid = start(dir, with_output("killed"));
    while (!fs::exists(second / "checkpoint.h5") && waitpid(pid, nullptr, WNOHANG) == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(pid, SIGKILL);
    wait_for(dir, pid);
    killed = fs::exists(second / "checkpoint.h5") && !fs::exists(second / "summary.csv");
  }
  ASSERT_TRUE(killed);
  ASSERT_TRUE(fs::exists(dir / "killed" / "v0va_0.0200" / "summary.csv"));
  const Result resumed = run(dir, {"sweep", "--resume", (dir / "killed").string()});
  ASSERT_EQ(resumed.status, 0) << resumed.err << crater::test::read_text(dir / "killed" / "log.txt")
                               << crater::test::read_text(second / "log.txt");
  EXPECT_NE(crater::test::read_text(dir / "killed" / "log.txt").find("sweep resumed: 1 runs finished, 1 continued"),
            std::string::npos);
  for (const char* r : {"v0va_0.0200", "v0va_0.0300", "v0va_0.0400"})
    for (const char* f : {"intruder.csv", "wall.csv", "energy.csv", "run.h5"})
      EXPECT_TRUE(binary_bytes(dir / "whole" / r / f) == binary_bytes(dir / "killed" / r / f)) << r << "/" << f;
  // sweep.csv: the same rows but for the computer time
  std::istringstream a(crater::test::read_text(dir / "whole" / "sweep.csv")), b(crater::test::read_text(dir / "killed" / "sweep.csv"));
  std::size_t rows = 0;
  for (std::string la, lb; std::getline(a, la) && std::getline(b, lb); ++rows) EXPECT_EQ(la.substr(0, la.rfind(',')), lb.substr(0, lb.rfind(',')));
  EXPECT_EQ(rows, 4u);
  const Result again = run(dir, {"sweep", "--resume", (dir / "killed").string()});
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("the sweep finished"), std::string::npos) << again.err;
}

// A scene whose [bed] file is relative: DIR/scene.toml holds it made absolute, the run itself
// (run.h5, its checkpoints) the scene file's text. Started as `crater run c.toml` in the
// scene's directory, killed, and resumed from another directory: the same outputs.
TEST(Resume, SceneWithARelativeBedFileResumesFromAnotherDirectory) {
  const fs::path dir = fs::temp_directory_path() / "crater_resume_bed_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "elsewhere");
  std::string scene = crater::test::read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  std::ofstream(dir / "pour.toml") << scene;
  ASSERT_EQ(run(dir, {"prepare", "pour.toml", "-o", "bed"}, CRATER_BINARY, dir).status, 0);
  const std::string bed = "[bed]\n";
  scene.insert(scene.find(bed) + bed.size(), "source = \"checkpoint\"\nfile = \"bed/bed.h5\"\n");
  scene += "hdf5_interval = 100\ncheckpoint_interval = 300\n";
  std::ofstream(dir / "c.toml") << scene;
  ASSERT_EQ(run(dir, {"run", "c.toml", "-o", "whole", "-q"}, CRATER_BINARY, dir).status, 0);
  bool killed = false;
  for (int attempt = 0; attempt < 3 && !killed; ++attempt) {
    fs::remove_all(dir / "killed");
    const pid_t pid = start(dir, {"run", "c.toml", "-o", "killed", "-q"}, CRATER_BINARY, dir);
    while (!fs::exists(dir / "killed" / "checkpoint.h5") && waitpid(pid, nullptr, WNOHANG) == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(pid, SIGKILL);
    wait_for(dir, pid);
    killed = fs::exists(dir / "killed" / "checkpoint.h5") && !fs::exists(dir / "killed" / "summary.csv");
  }
  ASSERT_TRUE(killed);
  // the scene file given again is DIR's, compared as DIR keeps it
  const Result resumed = run(dir, {"run", "--resume", "../killed", "../c.toml", "-q"}, CRATER_BINARY, dir / "elsewhere");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  for (const char* f : {"intruder.csv", "wall.csv", "energy.csv", "run.h5"})
    EXPECT_TRUE(binary_bytes(dir / "whole" / f) == binary_bytes(dir / "killed" / f)) << f;
  EXPECT_TRUE(fs::exists(dir / "killed" / "summary.csv"));
}
