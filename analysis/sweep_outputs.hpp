#pragma once
// The sweep-level measurements of `crater analyze` that gather what each run's analysis
// wrote (RUN/plots/*.csv), into the sweep's plots/ (docs/analysis.md).
#include <string>
#include <vector>

#include "analysis/analysis_output.hpp"
#include "analysis/analyze_directory.hpp"
#include "analysis/run_directory.hpp"

namespace crater::analysis {

// One row per run from a one-row table each run's analysis wrote (RUN/plots/file):
// the run's V0/V_a first, then the named columns. Runs without the table are left out.
std::vector<std::vector<double>> per_run_rows(const std::vector<RunDirectory>& runs, const std::string& file,
                                              const std::vector<std::string>& columns);

// F_early/(k_n D) against V0/V_a per bed realisation and pooled (early_peak_force_*.csv).
void early_peak_scaling_outputs(const std::vector<RunDirectory>& runs, const AnalysisOptions& options,
                                AnalysisOutput& out);

// The drag-law test on depths past every run's peak transient, with its leave-one-run-out check.
void drag_law_outputs(const std::vector<RunDirectory>& runs, const AnalysisOptions& options, AnalysisOutput& out);

// The bed of each run (realisations.csv), and the stop-and-go counts, the wall-intruder
// correlation, the anisotropy's cross-correlation lag and the bottom layers' cycles, one
// row per run.
void run_measure_tables(const std::vector<RunDirectory>& runs, AnalysisOutput& out);

}  // namespace crater::analysis
