#pragma once
// Synthetic run and sweep directories with known answers, for the `crater analyze` tests:
// a 2D intruder under an inertial drag a + g = c z + h V^2 (z below the surface), a wall
// load that jumps at a known arrival time, a closed energy ledger, and a sweep.csv whose
// F_max/(k_n D) follows a known power law.
#include <string>
#include <vector>

#include "io/snapshot_source.hpp"
#include "sim/snapshot.hpp"

namespace crater::test {

struct SyntheticTruth {
  double v0_over_va = 0, v0 = 0, v_a = 0;
  double impact_time = 0;   // s
  double arrival_time = 0;  // s, the front at the wall
  double bed_height = 0;    // m
  double front_speed = 0;   // m/s
  double sample_dt = 0;     // s, between rows of intruder.csv / wall.csv
  double f_max = 0;         // N, largest force in intruder.csv
  double f_max_time = 0;    // s
};

inline constexpr double kDragC = 300.0;  // 1/s^2
inline constexpr double kDragH = 0.4;    // 1/m
inline constexpr double kSweepExponent = 1.4;
inline constexpr double kSweepPrefactor = 0.5;

// Writes scene.toml (scenes/<scene_file> at v0_over_va), intruder.csv, wall.csv, energy.csv,
// summary.csv into dir (created). Vertical is y in 2D, z in 3D, as the engine writes them.
SyntheticTruth write_synthetic_run(const std::string& dir, double v0_over_va,
                                   const std::string& scene_file = "demo_2d_1000.toml");

// One run per speed (run_00, run_01, ...) plus sweep.csv.
std::vector<SyntheticTruth> write_synthetic_sweep(const std::string& dir, const std::vector<double>& v0_over_va);

// Frames in memory: grain pairs whose normal-force anisotropy follows
// a_n(t) = 0.2 + 0.5 exp(-((t - peak)/width)^2) about the vertical, and per-grain
// dissipation concentrated in one known cell in the last frame.
class SyntheticFrames : public SnapshotSource {
 public:
  SyntheticFrames(double t_end, std::size_t frames, double anisotropy_peak, double width);
  std::size_t frame_count() const override { return frames_; }
  Snapshot read(std::size_t frame) const override;
  double anisotropy_at(double t) const;
  double frame_time(std::size_t frame) const;

 private:
  double t_end_;
  std::size_t frames_;
  double peak_, width_;
};

}  // namespace crater::test
