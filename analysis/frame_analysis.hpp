#pragma once
// The observables that need frames (run.h5 via io's SnapshotSource): the normal-force
// anisotropy a_n(t), theta_f(t) with the intruder force on the same time axis and the lag
// between their peaks, and the map of where the energy was dissipated.
#include <cstddef>
#include <string>

#include "analysis/analysis_output.hpp"
#include "analysis/fabric_tensor.hpp"
#include "analysis/run_directory.hpp"
#include "io/snapshot_source.hpp"

namespace crater::analysis {

struct AnisotropySeries {
  std::vector<double> time, a_n, theta_f_deg;  // s, -, degrees
  std::vector<double> contacts;                // grain-grain contacts per frame
  std::size_t frames_without_contacts = 0;
};

AnisotropySeries anisotropy_series(const SnapshotSource& frames, const OrientationBins& bins);

// Writes anisotropy.csv, anisotropy_peaks.csv, dissipation_map.csv and their plots into
// out when the frames carry contacts / dissipation; notes what was skipped otherwise.
void analyze_frames(const SnapshotSource& frames, const RunDirectory& run, double impact, const OrientationBins& bins,
                    std::size_t map_cells, AnalysisOutput& out);

}  // namespace crater::analysis
