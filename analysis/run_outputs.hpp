#pragma once
// The per-run measurements of `crater analyze` beyond the intruder's own track, each
// writing its tables and plots into the run's plots/ (docs/analysis.md): the early-stage
// peak force, the stop-and-go spells and the wall force against the intruder force.
// analyze_run.cpp calls them in order.
#include <optional>
#include <vector>

#include "analysis/analysis_output.hpp"
#include "analysis/analyze_directory.hpp"
#include "analysis/run_directory.hpp"

namespace crater::analysis {

// The first disturbance's flight from the bed surface to the wall (wall_arrival.csv).
struct FrontFlight {
  double arrival_time = 0;  // s
  double travel_time = 0;   // s, arrival - impact
  double bed_height = 0;    // m, H: the surface under the impact point above the wall
  double speed = 0;         // m/s, H / travel_time
};

// The grains' downward push on the wall (N, minus the vertical component of wall.csv).
std::vector<double> wall_load(const RunDirectory& run);
// Height of the intruder's bottom above the wall (at height 0), m.
std::vector<double> intruder_bottom_height(const RunDirectory& run);

void early_peak_outputs(const RunDirectory& run, double impact, const std::optional<FrontFlight>& flight,
                        AnalysisOutput& out);
void stop_and_go_outputs(const RunDirectory& run, double impact, const AnalysisOptions& options, AnalysisOutput& out);
void wall_correlation_outputs(const RunDirectory& run, double impact, const std::optional<FrontFlight>& flight,
                              const AnalysisOptions& options, AnalysisOutput& out);

}  // namespace crater::analysis
