#pragma once
// Synthetic run and sweep directories with known answers, for the `crater analyze` tests:
// a 2D intruder under an inertial drag a + g = c z + h V^2 (z below the surface) after a
// short peak transient, a wall load that jumps at a known arrival time and echoes the
// intruder force one flight time later, a closed energy ledger, and a sweep.csv whose
// F_max/(k_n D) follows a known power law.
#include <cstdint>
#include <functional>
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

inline constexpr double kDragC = 300.0;        // 1/s^2
inline constexpr double kDragH = 0.4;          // 1/m
inline constexpr double kTransientTau = 5e-4;  // s: the peak transient lasts 2 tau after the impact
inline constexpr double kWallEcho = 0.5;       // the wall load carries this x the intruder force, a flight time later
inline constexpr double kSweepExponent = 1.4;
inline constexpr double kSweepPrefactor = 0.5;

// Writes scene.toml (scenes/<scene_file> at v0_over_va), intruder.csv, wall.csv, energy.csv,
// summary.csv into dir (created). Vertical is y in 2D, z in 3D, as the engine writes them.
// seed > 0 replaces the scene's [grains] seed (another bed realisation, same motion).
SyntheticTruth write_synthetic_run(const std::string& dir, double v0_over_va,
                                   const std::string& scene_file = "demo_2d_1000.toml", std::uint64_t seed = 0);

// One run per speed (run_00, run_01, ...) plus sweep.csv.
std::vector<SyntheticTruth> write_synthetic_sweep(const std::string& dir, const std::vector<double>& v0_over_va,
                                                  std::uint64_t seed = 0);

// Frames in memory: grain pairs whose normal-force anisotropy follows
// a_n(t) = 0.2 + 0.5 exp(-((t - peak)/width)^2) about the vertical (or a given a_n(t)),
// per-grain dissipation concentrated in one known cell in the last frame, and a
// displacement field (zero unless the bottom layers are set to oscillate). Optionally
// an intruder, for the anisotropy window around it.
class SyntheticFrames : public SnapshotSource {
 public:
  SyntheticFrames(double t_end, std::size_t frames, double anisotropy_peak, double width);
  std::size_t frame_count() const override { return frames_; }
  Snapshot read(std::size_t frame) const override;
  double anisotropy_at(double t) const;
  double frame_time(std::size_t frame) const;
  // a_n(t) instead of the Gaussian
  void set_anisotropy(std::function<double(double)> a_n) { anisotropy_ = std::move(a_n); }
  // an intruder disc of this radius (m) at (x, y)
  void set_intruder(double x, double y, double radius) {
    intruder_x_ = x;
    intruder_y_ = y;
    intruder_radius_ = radius;
  }
  // the grains whose reference centre is below `below` (m) move by u_y = -A sin(2 pi t / period)
  void set_bottom_oscillation(double amplitude, double period, double below) {
    bottom_amplitude_ = amplitude;
    bottom_period_ = period;
    bottom_below_ = below;
  }
  double bottom_displacement_at(double t) const;

 private:
  double t_end_;
  std::size_t frames_;
  double peak_, width_;
  std::function<double(double)> anisotropy_;
  double intruder_x_ = 0, intruder_y_ = 0, intruder_radius_ = 0;
  double bottom_amplitude_ = 0, bottom_period_ = 1, bottom_below_ = 0;
};

}  // namespace crater::test
