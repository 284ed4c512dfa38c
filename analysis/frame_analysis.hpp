#pragma once
// The observables that need frames (run.h5 via io's SnapshotSource), all from one pass
// over the frames: the normal-force anisotropy a_n(t), theta_f(t) over the whole bed and
// in a window around the intruder, with the intruder force on the same time axis, the lag
// between their peaks and the lead or lag from their cross-correlation; the mean vertical
// displacement of the bottom layers and its compression/decompression cycles; and the map
// of where the energy was dissipated.
#include <cstddef>
#include <string>

#include "analysis/analysis_output.hpp"
#include "analysis/analyze_directory.hpp"
#include "analysis/fabric_tensor.hpp"
#include "analysis/run_directory.hpp"
#include "io/snapshot_source.hpp"

namespace crater::analysis {

struct AnisotropySeries {
  std::vector<double> time, a_n, theta_f_deg;  // s, -, degrees
  std::vector<double> contacts;                // grain-grain contacts per frame
  // The same in the window around the intruder (grains_near_intruder); NaN in a frame
  // whose window holds no loaded contact (or that has no intruder).
  std::vector<double> window_a_n, window_theta_f_deg, window_contacts, window_grains;
  std::size_t frames_without_contacts = 0;
};

struct BottomDisplacementSeries {
  std::vector<double> time, mean, grains;  // s, m, grains in the bottom layers
  bool engine_reference = true;            // from the frames' displacement field (else a reference frame)
  double reference_time = 0;               // s, the reference frame's time when not the engine's
};

// Writes anisotropy.csv, anisotropy_peaks.csv, anisotropy_cross_correlation.csv,
// bottom_displacement.csv, bottom_displacement_cycles.csv, dissipation_map.csv and their
// plots into out when the frames carry contacts / displacements / dissipation; notes what
// was skipped otherwise.
void analyze_frames(const SnapshotSource& frames, const RunDirectory& run, double impact,
                    const AnalysisOptions& options, AnalysisOutput& out);

}  // namespace crater::analysis
