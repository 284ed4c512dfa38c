// `crater analyze` end to end on synthetic run and sweep directories with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/analyze_directory.hpp"
#include "analysis/csv_table.hpp"
#include "analysis/plot_png.hpp"
#include "analysis/intruder_motion.hpp"
#include "analysis/time_series.hpp"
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

std::string test_read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<double> fits_depths(const fs::path& plots) {
  return read_csv((plots / "drag_law_fits.csv").string()).column("depth_m");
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

  // Early-stage peak: the largest force before the reflected front is back at the intruder,
  // which climbs from the wall at the measured speed c and meets the intruder's bottom
  // between t_a + (H - penetration)/c and t_a + H/c.
  const fs::path early = plots / "early_peak_force.csv";
  const CsvTable track = read_csv((dir / "intruder.csv").string());
  const auto& ty = track.column("y");
  const auto& tt = track.column("time");
  const auto& tf = track.column("fy");
  const double penetration = ty.front() - *std::min_element(ty.begin(), ty.end());
  const double t_a = cell(early, "arrival_time_s"), c = cell(early, "front_speed_m_per_s");
  const double back = cell(early, "return_time_s");
  EXPECT_EQ(cell(early, "return_in_record"), 1.0);
  EXPECT_GE(back, t_a + (truth.bed_height - penetration) / c - 1e-12);
  EXPECT_LE(back, t_a + truth.bed_height / c + 1e-12);
  EXPECT_NEAR(cell(early, "doubled_flight_time_s"), 2 * (t_a - truth.impact_time), 1e-12);
  double largest_before = 0;
  for (std::size_t i = 0; i < tt.size(); ++i)
    if (tt[i] >= truth.impact_time && tt[i] <= back) largest_before = std::max(largest_before, tf[i]);
  EXPECT_DOUBLE_EQ(cell(early, "f_early_N"), largest_before);
  EXPECT_NEAR(cell(early, "f_largest_N"), truth.f_max, 1e-9 * truth.f_max);
  // Wall against intruder: the wall echoes the intruder force one flight time H/c later.
  const fs::path wc = plots / "wall_intruder_correlation.csv";
  const double flight = truth.bed_height / truth.front_speed;
  EXPECT_NEAR(cell(wc, "best_lag_s"), flight, 1.5 * truth.sample_dt);
  EXPECT_GT(cell(wc, "best_lag_correlation"), 0.5);  // the echo, plus the wall's own 200 N step and noise
  EXPECT_EQ(cell(wc, "lag_at_range_edge"), 0.0);
  EXPECT_GE(cell(wc, "paired_pulses"), 1.0);
  // the transient's pulse leaves within a few cm of the surface: its speed is the front's
  EXPECT_NEAR(cell(wc, "pulse_speed_m_per_s"), truth.front_speed, 0.01 * truth.front_speed);
  EXPECT_NEAR(cell(wc, "pulse_speed_over_grain_wave_speed"), cell(wc, "pulse_speed_m_per_s") / 245.256, 1e-4);
  // The drag keeps the contact force above the weight: no stop-and-go spell.
  EXPECT_EQ(cell(plots / "stop_and_go_summary.csv", "spells"), 0.0);
  EXPECT_EQ(read_csv((plots / "stop_and_go.csv").string()).rows(), 0u);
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

TEST(Analyze, FramesGiveWindowAnisotropyForceLagAndBottomCycles) {
  const fs::path dir = fresh_dir("analyze_frames_window");
  test::write_synthetic_run(dir.string(), 0.05);
  RunDirectory run = load_run_directory(dir.string());
  // An intruder force of irregular pulses after the impact (the synthetic drag is too
  // smooth to time a lag by), and a_n following it 3 ms ahead: the force follows a_n by +3 ms.
  const double impact = impact_time(run.intruder, run.parameters, "intruder.csv");
  for (std::size_t i = 0; i < run.intruder.time.size(); ++i) {
    const double t = run.intruder.time[i];
    double f = 0;
    for (double at : {0.005, 0.012, 0.016, 0.027, 0.035, 0.041, 0.058})
      f += 1000 * (1 + 10 * at) * std::exp(-std::pow((t - impact - at) / 1e-3, 2));
    run.intruder.force[i] = t < impact ? 0.0 : f;
  }
  const double lead = 3e-3, f_max = *std::max_element(run.intruder.force.begin(), run.intruder.force.end());
  const double amplitude = 1e-3, period = 0.02;
  auto make = [&]() {
    auto f = std::make_unique<test::SyntheticFrames>(0.08, 161, 0.0, 1.0);
    f->set_anisotropy(
        [&](double t) { return 0.2 + 0.5 * interpolate(run.intruder.time, run.intruder.force, t + lead) / f_max; });
    f->set_intruder(3.0, 9.0, 1.0);
    f->set_bottom_oscillation(amplitude, period, 1.0);  // 1 m = 5 D_p: the default bottom layers
    return f;
  };
  auto opener = [&](const std::string&, std::string&) -> std::unique_ptr<SnapshotSource> { return make(); };
  const AnalysisOutput out = analyze_run(run, {}, opener);
  const fs::path plots = dir / "plots";
  const CsvTable an = read_csv((plots / "anisotropy.csv").string());
  ASSERT_EQ(an.rows(), 161u);
  // the window (grains within 3 D_p = 0.6 m of the intruder's surface) sees the same
  // distribution of forces over directions as the whole bed, on fewer contacts
  std::size_t measured = 0;
  for (std::size_t i = 0; i < an.rows(); ++i) {
    EXPECT_GT(an.column("window_grains")[i], 50.0);
    if (std::isnan(an.column("window_a_n")[i])) continue;
    ++measured;
    EXPECT_NEAR(an.column("window_a_n")[i], an.column("a_n")[i], 0.03) << i;
    EXPECT_NEAR(an.column("window_theta_f_deg")[i], 90.0, 2.0) << i;
  }
  EXPECT_EQ(measured, an.rows());
  const fs::path xc = plots / "anisotropy_cross_correlation.csv";
  const double frame_dt = 0.08 / 160;
  EXPECT_NEAR(cell(xc, "bed_lag_s"), lead, 0.5 * frame_dt);
  EXPECT_NEAR(cell(xc, "bed_lag_over_tcol"), lead / run.parameters.t_col, 0.5 * frame_dt / run.parameters.t_col);
  EXPECT_GT(cell(xc, "bed_correlation"), 0.99);
  EXPECT_NEAR(cell(xc, "window_lag_s"), lead, 0.5 * frame_dt);
  EXPECT_EQ(cell(xc, "bed_lag_at_range_edge"), 0.0);
  // the bottom layers: u = -A sin(2 pi t / P) over four periods: 8 phases, 7 reversals, 4 cycles
  const CsvTable u = read_csv((plots / "bottom_displacement.csv").string());
  ASSERT_EQ(u.rows(), 161u);
  for (std::size_t i = 0; i < u.rows(); i += 7)
    EXPECT_NEAR(u.column("mean_vertical_displacement_m")[i],
                -amplitude * std::sin(2 * M_PI * u.column("time_s")[i] / period), 1e-12);
  const fs::path cycles = plots / "bottom_displacement_cycles.csv";
  EXPECT_EQ(cell(cycles, "first_phase"), -1.0);
  EXPECT_EQ(cell(cycles, "compression_phases"), 4.0);
  EXPECT_EQ(cell(cycles, "decompression_phases"), 4.0);
  EXPECT_EQ(cell(cycles, "reversals"), 7.0);
  EXPECT_EQ(cell(cycles, "cycles"), 4.0);
  EXPECT_EQ(cell(cycles, "engine_reference"), 1.0);
  EXPECT_NEAR(cell(cycles, "threshold_m"), 1e-4 * 0.2, 1e-15);
  unsetenv("DISPLAY");
  draw_plots(out);
  expect_plot(plots / "bottom_displacement.png", 900, 600, {palette_colour(0), palette_colour(1)});
  expect_plot(plots / "anisotropy.png", 900, 600, {palette_colour(0), palette_colour(1), palette_colour(3)});
}

TEST(Analyze, RealisationsPoolSweepsOfOneSystem) {
  const fs::path dir = fresh_dir("analyze_realisations");
  const std::vector<double> speeds = {0.01, 0.02, 0.04};
  test::write_synthetic_sweep((dir / "seed_7").string(), speeds, 7);
  test::write_synthetic_sweep((dir / "seed_8").string(), speeds, 8);
  const std::string crater = "env -u DISPLAY " + std::string(CRATER_BINARY) + " analyze ";
  std::string output;
  // a directory of sweeps is pooled only when asked
  EXPECT_EQ(run_command(crater + dir.string() + " --no-plots", &output), 2) << output;
  EXPECT_NE(output.find("--realisations pools them"), std::string::npos) << output;
  output.clear();
  ASSERT_EQ(run_command(crater + dir.string() + " --realisations --no-plots", &output), 0) << output;
  const std::string fits = test_read(dir / "plots" / "early_peak_force_fits.csv");
  for (const char* row : {"\nseed 7,3,", "\nseed 8,3,", "\npooled,6,", "\nover realisations,2,"})
    EXPECT_NE(fits.find(row), std::string::npos) << row << " in\n" << fits;
  // the same motion on both beds: one exponent, no spread between them
  const CsvTable slopes = read_csv((dir / "plots" / "early_peak_force_local_slopes.csv").string());
  ASSERT_EQ(slopes.rows(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(slopes.column("realisations")[i], 2.0);
    EXPECT_NEAR(slopes.column("slope_mean")[i], slopes.column("slope_of_means")[i], 1e-9);
  }
  EXPECT_EQ(read_csv((dir / "plots" / "early_peak_force_means.csv").string()).column("realisations").at(0), 2.0);
  EXPECT_TRUE(fs::exists(dir / "seed_7" / "plots" / "early_peak_force_fits.csv"));
  EXPECT_NE(output.find("directory of sweeps: 2 sweeps, 6 finished runs"), std::string::npos) << output;
  const std::string beds = test_read(dir / "plots" / "realisations.csv");
  EXPECT_NE(beds.find("\nseed_8/run_02,0.04,seed 8,8\n"), std::string::npos) << beds;
  // a sweep of another system is refused, naming both runs
  for (const char* run : {"run_00", "run_01", "run_02"}) {
    const fs::path scene = dir / "seed_8" / run / "scene.toml";
    std::string text = test_read(scene);
    text.replace(text.find("count = 1000"), 12, "count = 900");
    std::ofstream(scene) << text;
  }
  output.clear();
  EXPECT_EQ(run_command(crater + dir.string() + " --realisations --no-plots", &output), 2) << output;
  EXPECT_NE(output.find("different systems (1000 vs 900 grains)"), std::string::npos) << output;
  output.clear();
  EXPECT_EQ(run_command(crater + (dir / "seed_7").string() + " --realisations", &output), 2) << output;
  EXPECT_NE(output.find("--realisations needs a directory of sweep directories"), std::string::npos) << output;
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
  expect_plot(plots / "early_peak_force_scaling.png", 900, 600, {palette_colour(0)});
  expect_plot(plots / "early_peak_force_local_slopes.png", 900, 600, first);  // one bed: no interval to draw
  expect_plot(plots / "stop_and_go_sweep.png", 900, 600, first);
  expect_plot(plots / "wall_intruder_correlation_sweep.png", 900, 600, {palette_colour(0), palette_colour(1)});
  EXPECT_NE(output.find("analyze_sweep/plots: 18 tables, 10 plots"), std::string::npos) << output;
  // The early peak is the transient's, m (S + ...) with S proportional to V0: exponent 1
  // plus the h V^2 share of the peak (below 1.2% at these speeds).
  const std::string early_fits = test_read(plots / "early_peak_force_fits.csv");
  const auto pooled = early_fits.find("\npooled,5,");
  ASSERT_NE(pooled, std::string::npos) << early_fits;
  const double exponent = std::stod(early_fits.substr(pooled + 10));
  EXPECT_GE(exponent, 1.0);
  EXPECT_LT(exponent, 1.02);
  // Drag law: every run's transient ends, the depths lie past them, and with 5 runs each
  // one can be left out; all those verdicts agree with the (parallel) full one.
  const CsvTable transients = read_csv((plots / "drag_law_transients.csv").string());
  ASSERT_EQ(transients.rows(), speeds.size());
  double deepest = 0;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    EXPECT_EQ(transients.column("transient_ended")[i], 1.0);
    EXPECT_GT(transients.column("transient_end_time_s")[i], transients.column("peak_time_s")[i]);
    deepest = std::max(deepest, transients.column("transient_depth_m")[i]);
  }
  for (double d : fits_depths(plots)) EXPECT_GT(d, deepest);
  const CsvTable loo = read_csv((plots / "drag_law_leave_one_out.csv").string());
  ASSERT_EQ(loo.rows(), speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    EXPECT_EQ(loo.column("tested")[i], 1.0);
    EXPECT_EQ(loo.column("agrees")[i], 1.0);
  }
  EXPECT_NE(output.find("drag law, leaving one run out: 5 of 5 recomputed verdicts agree"), std::string::npos)
      << output;
  const CsvTable stops = read_csv((plots / "stop_and_go_sweep.csv").string());
  ASSERT_EQ(stops.rows(), speeds.size());
  EXPECT_EQ(stops.column("bed_seed")[0], 7.0);
  EXPECT_NE(test_read(plots / "realisations.csv").find("\nanalyze_sweep/run_00,0.01,seed 7,7\n"), std::string::npos);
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
