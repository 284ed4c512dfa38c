#pragma once
// `crater analyze DIR`: every observable of DESIGN.md section 1 that a run or sweep
// directory holds, as tidy CSV under DIR/plots/ plus the plots to draw. docs/analysis.md
// defines each quantity.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "analysis/analysis_output.hpp"
#include "analysis/arrival_detection.hpp"
#include "analysis/fabric_tensor.hpp"
#include "analysis/run_directory.hpp"
#include "io/snapshot_source.hpp"

namespace crater::analysis {

struct AnalysisOptions {
  OrientationBins bins;
  ArrivalSettings arrival;
  std::vector<double> depths;  // m, drag-law depths; empty = default_depths
  int depth_count = 4;
  std::size_t smoothing_half_width = 5;  // samples, velocity smoothing before a = dv/dt
  double confidence = 0.95;
  double fit_lo = 0, fit_hi = 1e300;     // V0/V_a range of the power-law fit
  std::size_t map_cells = 60;            // dissipation map cells across the box
  double stop_go_speed_fraction = 0.02;  // stop-and-go: moving down faster than this x V0
  double detrend_window_tcol = 10;       // full width of the running mean removed from the forces, in t_col
  double pulse_sigmas = 2;               // a force pulse: fluctuation above this many of its sigmas
  double window_dp = 3;                  // anisotropy window: grains within this many D_p of the intruder's surface
  double bottom_layers_dp = 5;           // bottom layers: grains whose reference centre is below this many D_p
  double reversal_threshold_dp = 1e-4;   // hysteresis of the bottom displacement's sign, in D_p
  double lag_window_tcol = 50;           // a_n against the force: correlated over this long after the impact, in t_col
  double transient_fraction = 0.5;       // drag law: the peak transient ends when a + g falls below this x its peak
};

// Opens the frames of a run directory; returns null with a reason when there are none
// (no run.h5, or crater built without the frame reader).
using FrameOpener = std::function<std::unique_ptr<SnapshotSource>(const std::string& dir, std::string& why_not)>;

// Analyses one run directory into run.path/plots.
AnalysisOutput analyze_run(const RunDirectory& run, const AnalysisOptions& options, const FrameOpener& open_frames);

// Analyses a sweep: every run into its own plots/ (returned first), then the sweep-level
// observables into DIR/plots (returned last).
std::vector<AnalysisOutput> analyze_sweep(const std::string& dir, const AnalysisOptions& options,
                                          const FrameOpener& open_frames);

// A directory of sweeps (`crater analyze --realisations`): no sweep.csv or intruder.csv of
// its own, sub-directories that are sweeps (the same system on beds of different seeds).
// Each sweep is analysed as above, then the runs of all of them are pooled as bed
// realisations into DIR/plots (returned last). Throws InputError when two sweeps are of
// different systems.
bool is_sweep_set_directory(const std::string& dir);
std::vector<AnalysisOutput> analyze_sweep_set(const std::string& dir, const AnalysisOptions& options,
                                              const FrameOpener& open_frames);

}  // namespace crater::analysis
