// `crater analyze` end to end on synthetic run and sweep directories with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "analysis/analyze_directory.hpp"
#include "analysis/csv_table.hpp"
#include "analysis/plot_png.hpp"
#include "png_check.hpp"
#include "sim/scene.hpp"
#include "synthetic_run.hpp"

using namespace crater;
using namespace crater::analysis;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::path(CRATER_TEST_OUTPUT_DIR) / name;
  fs::remove_all(p);
  return p;
}

int run_command(const std::string& cmd, std::string* output) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) *output += buf;
  return WEXITSTATUS(pclose(p));
}

double cell(const fs::path& csv, const std::string& column, std::size_t row = 0) {
  return read_csv(csv.string()).column(column).at(row);
}

// A plot: a PNG of the stated size, not blank, with at least some pixels of each colour.
void expect_plot(const fs::path& png, int width, int height, const std::vector<Rgb>& colours) {
  const auto img = test::read_png(png.string());
  ASSERT_TRUE(img.valid) << png;
  EXPECT_EQ(img.width, width) << png;
  EXPECT_EQ(img.height, height) << png;
  EXPECT_GT(img.distinct_colours(), 10u) << png;
  for (const Rgb& c : colours)
    EXPECT_GT(img.count(c), 40u) << png << " colour " << int(c[0]) << "," << int(c[1]) << "," << int(c[2]);
}

}  // namespace

TEST(Analyze, RunDirectoryMeasuresPeakArrivalAndEnergy) {
  const fs::path dir = fresh_dir("analyze_run");
  const auto truth = test::write_synthetic_run(dir.string(), 0.04);
  const RunDirectory run = load_run_directory(dir.string());
  const AnalysisOutput out = analyze_run(run, {}, nullptr);
  const fs::path plots = dir / "plots";
  EXPECT_NEAR(cell(plots / "intruder_peak.csv", "impact_time_s"), truth.impact_time, 1e-12);
  EXPECT_NEAR(cell(plots / "intruder_peak.csv", "f_max_N"), truth.f_max, 1e-9 * truth.f_max);
  // Arrival within one sample of the synthetic front, speed within that sample's error.
  const double arrival = cell(plots / "wall_arrival.csv", "arrival_time_s");
  EXPECT_GE(arrival, truth.arrival_time);
  EXPECT_LE(arrival, truth.arrival_time + truth.sample_dt);
  const double speed = cell(plots / "wall_arrival.csv", "propagation_speed_m_per_s");
  const double travel = truth.arrival_time - truth.impact_time;
  EXPECT_NEAR(speed, truth.front_speed, truth.front_speed * truth.sample_dt / travel);
  EXPECT_NEAR(cell(plots / "wall_arrival.csv", "speed_over_va"), 0.8, 0.8 * truth.sample_dt / travel);
  EXPECT_NEAR(cell(plots / "wall_arrival.csv", "bed_height_m"), truth.bed_height, 1e-9);
  // Closed ledger: closure at round-off.
  const CsvTable e = read_csv((plots / "energy_budget.csv").string());
  for (double c : e.column("closure")) EXPECT_LT(std::fabs(c), 1e-12);
  EXPECT_EQ(e.names.front(), "time_s");
  // Velocity against depth starts at V0 and depth 0.
  const CsvTable vd = read_csv((plots / "velocity_depth.csv").string());
  EXPECT_NEAR(vd.column("speed_m_per_s")[0], truth.v0, 1e-9);
  EXPECT_EQ(vd.column("depth_m")[0], 0.0);
  // No frame reader given: noted, not silently dropped.
  bool noted = false;
  for (const auto& n : out.notes) noted |= n.find("anisotropy and dissipation map skipped") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Analyze, FramesGiveAnisotropyPeakLagAndDissipationMap) {
  const fs::path dir = fresh_dir("analyze_frames");
  // V0 = 0.17 V_a = 36.9 m/s on the demo's grains: the synthetic force peaks at first
  // contact, within the 50 ms of frames
  const auto truth = test::write_synthetic_run(dir.string(), 0.17);
  const RunDirectory run = load_run_directory(dir.string());
  // a_n peaks 6 ms after the intruder force does (the synthetic force peaks at first contact).
  const double a_peak = truth.f_max_time + 6e-3;
  auto opener = [&](const std::string&, std::string&) -> std::unique_ptr<SnapshotSource> {
    return std::make_unique<test::SyntheticFrames>(0.05, 51, a_peak, 5e-3);
  };
  const AnalysisOutput out = analyze_run(run, {}, opener);
  const fs::path plots = dir / "plots";
  const CsvTable an = read_csv((plots / "anisotropy.csv").string());
  test::SyntheticFrames frames(0.05, 51, a_peak, 5e-3);
  ASSERT_EQ(an.rows(), 51u);
  for (std::size_t i = 0; i < an.rows(); i += 10) {
    // 10-degree bins average cos 2 theta over their width: the harmonic shrinks by sin(D)/D, D = 2 pi/36.
    const double bin_width = 2 * M_PI / 36, smoothing = std::sin(bin_width) / bin_width;
    EXPECT_NEAR(an.column("a_n")[i], smoothing * frames.anisotropy_at(an.column("time_s")[i]), 1e-4);
    EXPECT_NEAR(an.column("theta_f_deg")[i], 90.0, 1e-6);
  }
  const double frame_dt = 0.05 / 50;
  EXPECT_NEAR(cell(plots / "anisotropy_peaks.csv", "lag_s"), -6e-3, frame_dt);
  const CsvTable map = read_csv((plots / "dissipation_map.csv").string());
  double total = 0, hottest = 0, hot_x = 0, hot_y = 0;
  for (std::size_t i = 0; i < map.rows(); ++i) {
    total += map.column("dissipated_J")[i];
    if (map.column("dissipated_J")[i] > hottest) {
      hottest = map.column("dissipated_J")[i];
      hot_x = map.column("x_m")[i];
      hot_y = map.column("height_m")[i];
    }
  }
  EXPECT_DOUBLE_EQ(total, 5.0);
  EXPECT_NEAR(hot_x, 0.5, 0.1);  // the hot grain sits at (0.5, 0.5); cells are 0.1 m
  EXPECT_NEAR(hot_y, 0.5, 0.1);
  EXPECT_EQ(out.heat_maps.size(), 1u);
  unsetenv("DISPLAY");
  const auto pngs = draw_plots(out);
  EXPECT_EQ(pngs.size(), out.line_plots.size() + 1);
  expect_plot(plots / "anisotropy.png", 900, 600, {palette_colour(0), palette_colour(1)});
  expect_plot(plots / "anisotropy_direction.png", 900, 600, {palette_colour(2)});
  expect_plot(plots / "dissipation_map.png", 900, 700, {{102, 0, 13}});
}

TEST(Analyze, CommandOnASweepWritesEveryTable) {
  const fs::path dir = fresh_dir("analyze_sweep");
  const std::vector<double> speeds = {0.01, 0.02, 0.03, 0.05, 0.08};
  test::write_synthetic_sweep(dir.string(), speeds);
  std::string output;
  const int status = run_command("env -u DISPLAY " + std::string(CRATER_BINARY) + " analyze " + dir.string(), &output);
  ASSERT_EQ(status, 0) << output;
  const fs::path plots = dir / "plots";
  for (const char* f : {"peak_force_scaling.csv", "peak_force_fit.csv", "max_overlap.csv", "velocity_depth_sweep.csv",
                        "intruder_force_sweep.csv", "drag_law_points.csv", "drag_law_fits.csv", "drag_law_test.csv",
                        "propagation_speed.csv", "report.txt"})
    EXPECT_TRUE(fs::exists(plots / f)) << f;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const fs::path run_plots = dir / ("run_0" + std::to_string(i)) / "plots";
    for (const char* f : {"intruder_force.csv", "intruder_peak.csv", "velocity_depth.csv", "wall_force.csv",
                          "wall_arrival.csv", "energy_budget.csv"})
      EXPECT_TRUE(fs::exists(run_plots / f)) << run_plots / f;
  }
  // Power law of sweep.csv: exponent 1.4 within its interval.
  const double lo = cell(plots / "peak_force_fit.csv", "exponent_ci_low");
  const double hi = cell(plots / "peak_force_fit.csv", "exponent_ci_high");
  EXPECT_LT(lo, test::kSweepExponent);
  EXPECT_GT(hi, test::kSweepExponent);
  EXPECT_EQ(cell(plots / "peak_force_fit.csv", "points"), 5.0);
  // Inertial drag: every depth's slope is h.
  const CsvTable fits = read_csv((plots / "drag_law_fits.csv").string());
  ASSERT_GE(fits.rows(), 2u);
  for (double s : fits.column("slope_per_m")) EXPECT_NEAR(s, test::kDragH, 0.01 * test::kDragH);
  EXPECT_NE(output.find("drag law:"), std::string::npos) << output;
  EXPECT_NE(output.find("anisotropy and dissipation map skipped"), std::string::npos) << output;
  EXPECT_NE(output.find("anisotropy lag against V0/V_a skipped"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(plots / "anisotropy_lag.csv"));
  // Every plot: a PNG of the default size with its curves' colours.
  const std::vector<Rgb> first = {palette_colour(0)}, two = {palette_colour(0), palette_colour(1)};
  std::vector<Rgb> per_run;
  for (std::size_t i = 0; i < speeds.size(); ++i) per_run.push_back(palette_colour(i));
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const fs::path run_plots = dir / ("run_0" + std::to_string(i)) / "plots";
    expect_plot(run_plots / "intruder_force.png", 900, 600, first);
    expect_plot(run_plots / "velocity_depth.png", 900, 600, first);
    expect_plot(run_plots / "wall_force.png", 900, 600, two);
    expect_plot(run_plots / "energy_budget.png", 900, 600, {palette_colour(0), palette_colour(2), palette_colour(5)});
    expect_plot(run_plots / "energy_closure.png", 900, 600, first);
  }
  expect_plot(plots / "peak_force_scaling.png", 900, 600, two);
  expect_plot(plots / "max_overlap.png", 900, 600, first);
  expect_plot(plots / "velocity_depth_sweep.png", 900, 600, per_run);
  expect_plot(plots / "intruder_force_sweep.png", 900, 600, per_run);
  expect_plot(plots / "drag_law.png", 900, 600, two);
  expect_plot(plots / "propagation_speed.png", 900, 600, first);
  EXPECT_NE(output.find("6 plots"), std::string::npos) << output;
  // Propagation speed is 0.8 V_a for every run.
  const CsvTable propagation = read_csv((plots / "propagation_speed.csv").string());
  ASSERT_EQ(propagation.rows(), speeds.size());
  for (double r : propagation.column("speed_over_va")) EXPECT_NEAR(r, 0.8, 0.02);
}

TEST(Analyze, DamagedFramesCostOnlyTheFrameObservables) {
  const fs::path dir = fresh_dir("analyze_damaged_frames");
  test::write_synthetic_run(dir.string(), 0.03);
  struct Broken : SnapshotSource {
    std::size_t frame_count() const override { return 3; }
    Snapshot read(std::size_t) const override { throw InputError("run.h5: frame 000001 is truncated"); }
  };
  auto opener = [](const std::string&, std::string&) -> std::unique_ptr<SnapshotSource> {
    return std::make_unique<Broken>();
  };
  const AnalysisOutput out = analyze_run(load_run_directory(dir.string()), {}, opener);
  EXPECT_TRUE(fs::exists(dir / "plots" / "wall_arrival.csv"));
  bool noted = false;
  for (const auto& n : out.notes) noted |= n.find("stopped: run.h5: frame 000001 is truncated") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Analyze, SweepWithFramesTabulatesTheAnisotropyLag) {
  const fs::path dir = fresh_dir("analyze_sweep_frames");
  const std::vector<double> speeds = {0.02, 0.04, 0.06};
  const auto truths = test::write_synthetic_sweep(dir.string(), speeds);
  // Each run's a_n peaks a different time after its force peak: 2, 4, 6 ms.
  auto opener = [&](const std::string& run_dir, std::string&) -> std::unique_ptr<SnapshotSource> {
    for (std::size_t i = 0; i < speeds.size(); ++i)
      if (fs::path(run_dir).filename() == "run_0" + std::to_string(i))
        return std::make_unique<test::SyntheticFrames>(truths[i].f_max_time + 0.03, 101,
                                                       truths[i].f_max_time + 2e-3 * (i + 1), 5e-3);
    return nullptr;
  };
  const auto outputs = analyze_sweep(dir.string(), {}, opener);
  ASSERT_EQ(outputs.size(), speeds.size() + 1);
  const CsvTable lag = read_csv((dir / "plots" / "anisotropy_lag.csv").string());
  ASSERT_EQ(lag.rows(), speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    EXPECT_DOUBLE_EQ(lag.column("v0_over_va")[i], speeds[i]);
    const double frame_interval = (truths[i].f_max_time + 0.03) / 100;
    EXPECT_NEAR(lag.column("lag_s")[i], -2e-3 * (i + 1), frame_interval);
  }
}

TEST(Analyze, ThreeDimensionalRunReadsTheZColumns) {
  const fs::path dir = fresh_dir("analyze_run_3d");
  const auto truth = test::write_synthetic_run(dir.string(), 0.05, "small_3d_2000.toml");
  const RunDirectory run = load_run_directory(dir.string());
  EXPECT_EQ(run.parameters.dimension, 3);
  analyze_run(run, {}, nullptr);
  const fs::path plots = dir / "plots";
  EXPECT_NEAR(cell(plots / "intruder_peak.csv", "f_max_N"), truth.f_max, 1e-9 * truth.f_max);
  const double arrival = cell(plots / "wall_arrival.csv", "arrival_time_s");
  EXPECT_GE(arrival, truth.arrival_time);
  EXPECT_LE(arrival, truth.arrival_time + truth.sample_dt);
  // Hertz: the force scale is k_n D_p^2 (k_n in Pa).
  EXPECT_NEAR(cell(plots / "intruder_peak.csv", "f_max_over_knd"), truth.f_max / (1e6 * 0.2 * 0.2), 1e-9);
  EXPECT_NEAR(cell(plots / "wall_arrival.csv", "grain_wave_speed_m_per_s"), 245.256, 1e-3);
}

TEST(Analyze, BadDirectoryIsAnInputError) {
  std::string output;
  EXPECT_EQ(run_command(std::string(CRATER_BINARY) + " analyze " + CRATER_TEST_OUTPUT_DIR, &output), 2) << output;
  EXPECT_NE(output.find("neither a run directory"), std::string::npos);
}

TEST(Analyze, BadOptionsNameTheOption) {
  // Checked before the directory is read: exit 2, one line naming the option.
  const std::string cmd = std::string(CRATER_BINARY) + " analyze " + CRATER_TEST_OUTPUT_DIR;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {" --fit-min 0.5 --fit-max 0.1", "--fit-min must be below --fit-max"},
      {" --confidence 1.5", "--confidence must be in (0, 1)"},
      {" --bins 2", "--bins"}};
  for (const auto& [args, message] : cases) {
    std::string output;
    EXPECT_EQ(run_command(cmd + args, &output), 2) << args << ": " << output;
    EXPECT_NE(output.find(message), std::string::npos) << args << ": " << output;
  }
}
