#pragma once
// A run directory as `crater analyze` reads it (docs/run-directory.md): the scene (for
// V_a, k_n, D_p, g and the intruder), intruder.csv, and wall.csv / energy.csv /
// summary.csv when present. A sweep directory holds sweep.csv and one run directory per speed.
#include <optional>
#include <string>
#include <vector>

#include "analysis/csv_table.hpp"

namespace crater::analysis {

struct RunParameters {
  int dimension = 2;
  double v_a = 0;                 // m/s, the study's acoustic speed scale
  double grain_speed = 0;         // m/s, D_p sqrt(k_n/m): the wave-speed scale of a grain chain
  double v0 = 0, v0_over_va = 0;  // m/s
  double force_scale = 0;         // N: k_n D_p (Hooke) or k_n D_p^2 (Hertz), for F/(k_n D)
  double d_p = 0;                 // m
  double gravity = 0;             // m/s^2
  double intruder_diameter = 0;   // m
  double intruder_mass = 0;       // kg
  double launch_gap = 0;          // m, gap between intruder bottom and bed surface at launch (NaN: not known, placed explicitly)
};

struct IntruderTrack {
  std::vector<double> time;      // s
  std::vector<double> height;    // m, vertical coordinate of the centre
  std::vector<double> velocity;  // m/s, vertical component (negative downward)
  std::vector<double> force;     // N, vertical component of the contact force (positive up)
};

struct RunDirectory {
  std::string path;
  RunParameters parameters;
  IntruderTrack intruder;
  std::optional<CsvTable> wall, energy, summary;
  std::string failed;  // first line of FAILED when the run stopped early (guard, output, signal), else empty
};

// Throws InputError naming the file when scene.toml or intruder.csv is missing or bad.
RunDirectory load_run_directory(const std::string& dir);

bool is_sweep_directory(const std::string& dir);  // has sweep.csv
bool is_run_directory(const std::string& dir);    // has intruder.csv
// The first line of DIR/FAILED (a run that stopped early: a guard, a failed output, a
// signal), "(no reason given)" for an empty one, "" when there is none.
std::string stop_reason(const std::string& dir);

// Run sub-directories of a sweep, sorted by name.
std::vector<std::string> sweep_runs(const std::string& dir);

// Index of the vertical axis: y (1) in 2D, z (2) in 3D.
inline int vertical_axis(int dimension) { return dimension == 3 ? 2 : 1; }

}  // namespace crater::analysis
