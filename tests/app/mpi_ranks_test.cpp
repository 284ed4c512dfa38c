// crater under mpirun (app/mpi_ranks.hpp): a sweep over 2 and 3 ranks, and prepare --seeds
// over 2, give the files of one process byte for byte (each run is one rank's, so nothing
// but its timing can differ); one run shared among 2 and 3 ranks (the domain decomposition)
// writes the files of one rank; what is not built over ranks is refused with its key.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "io/hdf5_archive_source.hpp"
#include "tests/read_text.hpp"
#include "tests/render/ffprobe.hpp"

namespace fs = std::filesystem;
using crater::test::read_text;

namespace {
int run(const std::string& cmd) { return WEXITSTATUS(std::system(cmd.c_str())); }

// One thread per rank, so that every rank has one worker and the runs spread over all of them.
std::string mpirun(int ranks) {
  return std::string("OMP_NUM_THREADS=1 ") + CRATER_MPIEXEC + " --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " ";
}

// The CSV's rows without the column(s) that time the work.
std::string without_column(const std::string& csv, const std::string& column) {
  std::istringstream in(csv);
  std::string header, line, out;
  std::getline(in, header);
  std::vector<std::string> names;
  {
    std::stringstream h(header);
    for (std::string c; std::getline(h, c, ',');) names.push_back(c);
  }
  for (in.seekg(0); std::getline(in, line);) {
    std::stringstream cells(line);
    std::size_t k = 0;
    for (std::string c; std::getline(cells, c, ','); ++k)
      if (k >= names.size() || names[k] != column) out += c + ",";
    out += "\n";
  }
  return out;
}

// tests/data/sweep_small_2d.toml with `output` added to its [output] section and `tail` at
// its end, as DIR/scene.toml.
fs::path small_scene(const fs::path& dir, const std::string& output, const std::string& tail = "") {
  std::string text = read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/sweep_small_2d.toml");
  text.replace(text.find("interval = 20"), 13, "interval = 20\n" + output);
  text += tail;
  const fs::path scene = dir / "scene.toml";
  std::ofstream(scene) << text;
  return scene;
}

// `launcher` crater run SCENE -o DIR/NAME OPTIONS, its bed cache DIR/cache, its output in
// DIR/NAME.txt; the exit status.
int crater_run(const std::string& launcher, const fs::path& dir, const fs::path& scene, const std::string& name,
               const std::string& options) {
  return run(launcher + "env CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " run '" + scene.string() +
             "' -o '" + (dir / name).string() + "' " + options + " > '" + (dir / (name + ".txt")).string() + "' 2>&1");
}

const char* kSpeeds[] = {"v0va_0.0080", "v0va_0.0300", "v0va_0.0600"};
}  // namespace

TEST(MpiRanks, SweepOverTwoAndThreeRanksGivesTheOneProcessFiles) {
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_sweep_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = std::string(CRATER_SOURCE_DIR) + "/tests/data/sweep_small_2d.toml";
  auto sweep = [&](const std::string& launcher, const std::string& name) {
    // each with its own bed cache: rank 0 prepares the bed and hands it to the others
    return run(launcher + "env CRATER_BED_CACHE='" + (dir / name / "cache").string() + "' " + CRATER_BINARY + " sweep " + scene +
               " --v0-over-va 0.008,0.03,0.06 -o '" + (dir / name / "sweep").string() + "' > '" + (dir / (name + ".txt")).string() +
               "' 2>&1");
  };
  ASSERT_EQ(sweep("OMP_NUM_THREADS=1 ", "one"), 0) << read_text(dir / "one.txt");
  for (int ranks : {2, 3}) {
    const std::string name = "ranks" + std::to_string(ranks);
    ASSERT_EQ(sweep(mpirun(ranks), name), 0) << read_text(dir / (name + ".txt"));
    const fs::path out = dir / name / "sweep";
    EXPECT_EQ(without_column(read_text(out / "sweep.csv"), "run_time"), without_column(read_text(dir / "one/sweep/sweep.csv"), "run_time"))
        << name;
    for (const char* sub : kSpeeds)
      for (const char* file : {"intruder.csv", "wall.csv", "energy.csv"}) {
        const std::string mine = read_text(out / sub / file);
        EXPECT_FALSE(mine.empty()) << name << ": " << sub << "/" << file;
        EXPECT_TRUE(mine == read_text(dir / "one/sweep" / sub / file)) << name << ": " << sub << "/" << file << " differs from one process's";
      }
    const std::string log = read_text(out / "log.txt");
    EXPECT_NE(log.find("over " + std::to_string(ranks) + " MPI ranks"), std::string::npos) << log;
    // with one worker per rank and three runs, the last rank ran one (rank 0 holds its
    // first run for seconds; the others ask within milliseconds)
    EXPECT_NE(log.find("(rank " + std::to_string(ranks - 1) + ")"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out / "bed_for_ranks.h5")) << "the bed handed to the ranks is removed once read";
  }
}

TEST(MpiRanks, SweepWithTwoRanksPerImpactGivesTheOneProcessFiles) {
  // four ranks in two groups of two, each impact shared among the ranks of its group
  // (bitwise one rank's run, without energy.csv)
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_sweep_groups_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = std::string(CRATER_SOURCE_DIR) + "/tests/data/sweep_small_2d.toml";
  auto sweep = [&](const std::string& launcher, const std::string& name, const std::string& options) {
    return run(launcher + "env CRATER_BED_CACHE='" + (dir / "cache").string() + "' " + CRATER_BINARY + " sweep " + scene +
               " --v0-over-va 0.008,0.03,0.06 -o '" + (dir / name).string() + "' " + options + " > '" + (dir / (name + ".txt")).string() +
               "' 2>&1");
  };
  ASSERT_EQ(sweep("OMP_NUM_THREADS=1 ", "one", ""), 0) << read_text(dir / "one.txt");
  ASSERT_EQ(sweep(mpirun(4), "groups", "--ranks-per-impact 2"), 0) << read_text(dir / "groups.txt");
  EXPECT_EQ(without_column(read_text(dir / "groups/sweep.csv"), "run_time"), without_column(read_text(dir / "one/sweep.csv"), "run_time"));
  for (const char* sub : kSpeeds) {
    for (const char* file : {"intruder.csv", "wall.csv"}) {
      const std::string mine = read_text(dir / "groups" / sub / file);
      EXPECT_FALSE(mine.empty()) << sub << "/" << file;
      EXPECT_TRUE(mine == read_text(dir / "one" / sub / file)) << sub << "/" << file << " differs from one process's";
    }
    EXPECT_FALSE(fs::exists(dir / "groups" / sub / "energy.csv"));
    EXPECT_NE(read_text(dir / "groups" / sub / "scene.toml").find("energy_csv = false"), std::string::npos);
  }
  const std::string log = read_text(dir / "groups/log.txt");
  EXPECT_NE(log.find("over 2 groups of 2 MPI ranks"), std::string::npos) << log;
  EXPECT_NE(log.find("(ranks 2-3)"), std::string::npos) << "the second group ran one:\n" << log;
  EXPECT_NE(read_text(dir / "groups" / kSpeeds[1] / "log.txt").find("ranks            2 MPI ranks (ranks 2-3 of the sweep)"),
            std::string::npos);
  // a rank count the groups do not divide, and a resume in the other mode, are refused
  EXPECT_EQ(sweep(mpirun(3), "three", "--ranks-per-impact 2"), 2);
  EXPECT_NE(read_text(dir / "three.txt").find("mpirun started 3 ranks, which 2 does not divide"), std::string::npos)
      << read_text(dir / "three.txt");
  EXPECT_FALSE(fs::exists(dir / "three"));
  fs::remove(dir / "one" / kSpeeds[2] / "summary.csv");  // (a run left to resume)
  EXPECT_EQ(run(mpirun(2) + CRATER_BINARY + " sweep --resume '" + (dir / "one").string() + "' --ranks-per-impact 2 > '" +
                (dir / "resume.txt").string() + "' 2>&1"),
            2);
  EXPECT_NE(read_text(dir / "resume.txt").find("resume it without --ranks-per-impact"), std::string::npos) << read_text(dir / "resume.txt");
}

TEST(MpiRanks, PrepareSeedsOverTwoRanksGivesTheOneProcessBeds) {
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_prepare_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = std::string(CRATER_SOURCE_DIR) + "/tests/data/sweep_small_2d.toml";
  auto prepare = [&](const std::string& launcher, const std::string& name) {
    return run(launcher + "env CRATER_BED_CACHE='" + (dir / name / "cache").string() + "' " + CRATER_BINARY + " prepare " + scene +
               " --seeds 1-3 -o '" + (dir / name / "beds").string() + "' > '" + (dir / (name + ".txt")).string() + "' 2>&1");
  };
  ASSERT_EQ(prepare("OMP_NUM_THREADS=1 ", "one"), 0) << read_text(dir / "one.txt");
  ASSERT_EQ(prepare(mpirun(2), "two"), 0) << read_text(dir / "two.txt");
  const std::string beds = read_text(dir / "two/beds/beds.csv");
  EXPECT_EQ(without_column(beds, "seconds"), without_column(read_text(dir / "one/beds/beds.csv"), "seconds"));
  EXPECT_EQ(std::count(beds.begin(), beds.end(), '\n'), 4) << beds;
  for (const char* seed : {"seed-1", "seed-2", "seed-3"}) {
    const std::string data = read_text(dir / "two/beds" / seed / "bed.data");
    EXPECT_FALSE(data.empty()) << seed;
    EXPECT_TRUE(data == read_text(dir / "one/beds" / seed / "bed.data")) << seed << "/bed.data differs from one process's";
  }
}

TEST(MpiRanks, OneRunOverTwoAndThreeRanksGivesTheOneRankFiles) {
  // the run shared among the ranks (domain decomposition): its trajectory is bitwise one
  // rank's, so are the files it writes (the run's wall time aside)
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_run_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = std::string(CRATER_SOURCE_DIR) + "/tests/data/sweep_small_2d.toml";
  const auto crater_run = [&](const std::string& launcher, const std::string& name) {
    return ::crater_run(launcher, dir, scene, name, "");
  };
  ASSERT_EQ(crater_run("OMP_NUM_THREADS=1 ", "one"), 0) << read_text(dir / "one.txt");
  for (int ranks : {2, 3}) {
    const std::string name = "ranks" + std::to_string(ranks);
    ASSERT_EQ(crater_run(mpirun(ranks), name), 0) << read_text(dir / (name + ".txt"));
    for (const char* f : {"intruder.csv", "wall.csv"})
      EXPECT_EQ(read_text(dir / name / f), read_text(dir / "one" / f)) << name << "/" << f;
    EXPECT_EQ(without_column(read_text(dir / name / "summary.csv"), "run_time"),
              without_column(read_text(dir / "one" / "summary.csv"), "run_time"));
    const std::string log = read_text(dir / name / "log.txt");
    EXPECT_NE(log.find("ranks            " + std::to_string(ranks) + " MPI ranks"), std::string::npos) << log;
    EXPECT_NE(log.find("energy.csv       not written"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir / name / "energy.csv"));
    const std::string out = read_text(dir / (name + ".txt"));
    EXPECT_EQ(out.find("summary:"), out.rfind("summary:")) << "printed once, by rank 0:\n" << out;
  }
}

TEST(MpiRanks, A3DRunOverFourRanksInBricksGivesTheOneRankFiles) {
  // 3D over 4 ranks: 2 x 2 bricks over x and y (the log says so), the files of one rank
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_bricks_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = read_text(fs::path(CRATER_SOURCE_DIR) / "tests/data/prepare_small_3d.toml");
  text += "\n[intruder]\ndiameter_over_dp = 3\nv0_over_va = 0.03\nmax_time = 0.03\n\n[output]\ninterval = 20\nenergy_csv = false\n";
  const fs::path scene = dir / "scene.toml";
  std::ofstream(scene) << text;
  const auto crater_run = [&](const std::string& launcher, const std::string& name) {
    return ::crater_run(launcher, dir, scene, name, "-q");
  };
  ASSERT_EQ(crater_run("OMP_NUM_THREADS=1 ", "one"), 0) << read_text(dir / "one.txt");
  ASSERT_EQ(crater_run(mpirun(4), "four"), 0) << read_text(dir / "four.txt");
  for (const char* f : {"intruder.csv", "wall.csv"}) {
    EXPECT_FALSE(read_text(dir / "one" / f).empty()) << f;
    EXPECT_EQ(read_text(dir / "four" / f), read_text(dir / "one" / f)) << f;
  }
  const std::string log = read_text(dir / "four" / "log.txt");
  EXPECT_NE(log.find("4 MPI ranks x 1 threads: 2 x 2 bricks of 0.5 x 0.5 m over x and y"), std::string::npos) << log;
  EXPECT_NE(log.find("decomposition    per rank"), std::string::npos) << log;
}

TEST(MpiRanks, ARunStoppedOnSomeRanksResumesOnOthersAsNeverStopped) {
  // a checkpoint holds the whole run in one rank's order: it goes on over any rank count
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_resume_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // (without energy.csv, which a run over ranks does not write: a run begun on one rank with
  // it resumes on one rank only; mpirun passes SIGTERM on to its ranks a second or so late:
  // the run must last longer)
  const fs::path scene = small_scene(dir, "checkpoint_interval = 2000\nenergy_csv = false", "\n[time]\nsteps = 200000\n");
  const std::string cache = "env CRATER_BED_CACHE='" + (dir / "cache").string() + "' ";
  ASSERT_EQ(run("OMP_NUM_THREADS=1 " + cache + CRATER_BINARY + " run '" + scene.string() + "' -o '" + (dir / "whole").string() +
                "' -q > '" + (dir / "whole.txt").string() + "' 2>&1"),
            0)
      << read_text(dir / "whole.txt");
  // SIGTERM to the launcher once the first checkpoint is on disk, then the rest on other ranks
  for (const auto& [stop_on, resume_on] : {std::pair<int, int>{2, 1}, std::pair<int, int>{1, 2}}) {
    const std::string name = "stopped_on_" + std::to_string(stop_on);
    const fs::path stopped = dir / name;
    const std::string launcher = stop_on > 1 ? mpirun(stop_on) : std::string("OMP_NUM_THREADS=1 ");
    const std::string stop = "bash -c '" + launcher + cache + CRATER_BINARY + " run " + scene.string() + " -o " + stopped.string() +
                             " -q > " + (dir / (name + ".txt")).string() + " 2>&1 & pid=$!; while [ ! -f " +
                             (stopped / "checkpoint.h5").string() + " ]; do kill -0 $pid 2>/dev/null || exit 3; sleep 0.01; done; " +
                             "kill -TERM $pid; wait $pid; exit 0'";
    ASSERT_EQ(run(stop), 0) << "the run ended before its first checkpoint:\n" << read_text(dir / (name + ".txt"));
    ASSERT_TRUE(fs::exists(stopped / "checkpoint.h5"));
    EXPECT_FALSE(fs::exists(stopped / "summary.csv")) << "stopped, not finished";
    const std::string again = resume_on > 1 ? mpirun(resume_on) : std::string("OMP_NUM_THREADS=1 ");
    ASSERT_EQ(run(again + cache + CRATER_BINARY + " run --resume '" + stopped.string() + "' -q > '" + (dir / (name + "_resumed.txt")).string() +
                  "' 2>&1"),
              0)
        << read_text(dir / (name + "_resumed.txt"));
    for (const char* f : {"intruder.csv", "wall.csv"})
      EXPECT_EQ(read_text(stopped / f), read_text(dir / "whole" / f)) << name << "/" << f;
    EXPECT_EQ(without_column(read_text(stopped / "summary.csv"), "run_time"),
              without_column(read_text(dir / "whole" / "summary.csv"), "run_time"));
    const std::string log = read_text(stopped / "log.txt");
    EXPECT_NE(log.find("resumed from"), std::string::npos) << log;
    if (resume_on > 1) {
      EXPECT_NE(log.find("ranks            2 MPI ranks"), std::string::npos) << log;
    }
  }
}

TEST(MpiRanks, OneRunOverTwoRanksWritesItsFramesAndVideosOnce) {
  // run.h5, vtu/ and an in-situ video written by rank 0 from the frames gathered from every
  // rank: the frames are one rank's (by id, and the contacts as a set), without the
  // dissipated energy (no energy ledger over ranks)
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_frames_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = small_scene(dir, "hdf5_interval = 400\nvtu_interval = 1200\nenergy_csv = false",
                                     "\n[[video]]\nview = \"force-chains\"\ninterval = 1200\nwidth = 160\nheight = 96\n");
  const auto crater_run = [&](const std::string& launcher, const std::string& name) {
    return ::crater_run(launcher, dir, scene, name, "-q");
  };
  ASSERT_EQ(crater_run("OMP_NUM_THREADS=1 ", "one"), 0) << read_text(dir / "one.txt");
  ASSERT_EQ(crater_run(mpirun(2), "two"), 0) << read_text(dir / "two.txt");
  EXPECT_EQ(read_text(dir / "two" / "intruder.csv"), read_text(dir / "one" / "intruder.csv"));
  const crater::Hdf5ArchiveSource one((dir / "one" / "run.h5").string()), two((dir / "two" / "run.h5").string());
  ASSERT_EQ(two.frame_count(), one.frame_count());
  ASSERT_GT(one.frame_count(), 3u);
  crater::SnapshotFields dissipation;
  dissipation.dissipation = true;
  EXPECT_TRUE(one.missing(dissipation).empty());
  EXPECT_NE(two.missing(dissipation).find("several MPI ranks"), std::string::npos) << two.missing(dissipation);
  std::size_t intruder_contacts = 0;
  for (std::size_t f = 0; f < one.frame_count(); ++f) {
    const crater::Snapshot a = one.read(f), b = two.read(f);
    ASSERT_EQ(b.step, a.step);
    ASSERT_EQ(b.particle_count(), a.particle_count());
    EXPECT_FALSE(a.dissipated.empty());
    EXPECT_TRUE(b.dissipated.empty()) << "no ledger over ranks: no dissipated energy";
    // particles by id: the same bits
    std::map<std::int64_t, std::size_t> at;
    for (std::size_t k = 0; k < a.particle_count(); ++k) at[a.id[k]] = k;
    int differ = 0;
    for (std::size_t k = 0; k < b.particle_count(); ++k)
      for (int d = 0; d < 3; ++d) {
        const std::size_t j = at.at(b.id[k]);
        differ += a.position[3 * j + d] != b.position[3 * k + d] || a.velocity[3 * j + d] != b.velocity[3 * k + d] ||
                  a.displacement[3 * j + d] != b.displacement[3 * k + d];
      }
    EXPECT_EQ(differ, 0) << "frame " << f;
    // contacts by the ids of their particles (the wall as -1): the same set, the same forces
    const auto contacts = [](const crater::Snapshot& s) {
      std::map<std::pair<std::int64_t, std::int64_t>, std::array<double, 4>> out;
      for (std::size_t c = 0; c < s.contact_count(); ++c) {
        const std::int64_t j = s.contact_j[c] < 0 ? -1 : s.id[static_cast<std::size_t>(s.contact_j[c])];
        out[{s.id[static_cast<std::size_t>(s.contact_i[c])], j}] = {s.force_normal[3 * c], s.force_normal[3 * c + 1],
                                                                    s.force_tangential[3 * c], s.overlap[c]};
      }
      return out;
    };
    const auto ca = contacts(a), cb = contacts(b);
    EXPECT_EQ(cb.size(), b.contact_count()) << "each contact once";
    EXPECT_TRUE(ca == cb) << "frame " << f << ": " << ca.size() << " and " << cb.size() << " contacts";
    for (std::size_t c = 0; c < a.contact_count(); ++c) intruder_contacts += a.kind[static_cast<std::size_t>(std::max(0, a.contact_j[c]))] != crater::ParticleKind::grain;
  }
  EXPECT_GT(intruder_contacts, 0u) << "frames with the intruder's contacts";
  // vtu/: the same frames; the video: its frames
  std::map<std::string, std::vector<fs::path>> vtu;
  for (const char* name : {"one", "two"}) {
    for (const auto& entry : fs::directory_iterator(dir / name / "vtu"))
      if (entry.path().extension() == ".vtu") vtu[name].push_back(entry.path());
    std::sort(vtu[name].begin(), vtu[name].end());
  }
  ASSERT_EQ(vtu["two"].size(), vtu["one"].size());
  ASSERT_GT(vtu["one"].size(), 2u);
  const auto grid = [](const fs::path& path) {  // read back by VTK's own reader
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    return vtkSmartPointer<vtkUnstructuredGrid>(reader->GetOutput());
  };
  for (std::size_t f = 0; f < vtu["one"].size(); ++f) {
    const auto a = grid(vtu["one"][f]), b = grid(vtu["two"][f]);
    EXPECT_GT(a->GetNumberOfPoints(), 0);
    EXPECT_EQ(b->GetNumberOfPoints(), a->GetNumberOfPoints()) << vtu["two"][f];
    EXPECT_EQ(b->GetNumberOfCells(), a->GetNumberOfCells()) << vtu["two"][f];
  }
  const auto video_one = crater::test::ffprobe((dir / "one" / "videos" / "force-chains.mp4").string());
  const auto video_two = crater::test::ffprobe((dir / "two" / "videos" / "force-chains.mp4").string());
  ASSERT_TRUE(video_one.count("nb_read_frames")) << "ffprobe of the one-rank video";
  EXPECT_EQ(video_two.count("nb_read_frames") ? video_two.at("nb_read_frames") : "none", video_one.at("nb_read_frames"));
  const std::string log = read_text(dir / "two" / "log.txt");
  EXPECT_NE(log.find("frames           without the dissipated energy"), std::string::npos) << log;
}

TEST(MpiRanks, AVideoOfTheDissipatedEnergyOverRanksIsRefusedByItsKey) {
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_run_refused_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scene = small_scene(dir, "", "\n[[video]]\nview = \"quantity\"\nquantity = \"dissipated\"\n");
  const std::string cmd = mpirun(2) + CRATER_BINARY + " run '" + scene.string() + "' -o '" + (dir / "run").string() + "' > '" +
                          (dir / "out.txt").string() + "' 2>&1";
  EXPECT_EQ(run(cmd), 2);
  const std::string out = read_text(dir / "out.txt");
  EXPECT_NE(out.find("[video] quantity"), std::string::npos) << out;
  EXPECT_NE(out.find("not built for a run over several MPI ranks"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "run")) << "nothing written";
}

TEST(MpiRanks, RenderingOnTwoRanksIsRefusedWithTheReason) {
  const fs::path dir = fs::temp_directory_path() / "crater_mpi_render_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = mpirun(2) + CRATER_BINARY + " render '" + (dir / "nothing").string() + "' > '" + (dir / "out.txt").string() +
                          "' 2>&1";
  EXPECT_NE(run(cmd), 0);
  const std::string out = read_text(dir / "out.txt");
  EXPECT_NE(out.find("crater render: error: one rendering runs on one rank and mpirun started 2"), std::string::npos) << out;
  EXPECT_EQ(out.find("crater render: error", out.find("crater render: error") + 1), std::string::npos) << "said once:\n" << out;
}
