// Per sweep: the bed each run stands on, and one row per run of the per-run measurements
// (stop and go, wall against intruder, anisotropy cross-correlation, bottom-layer cycles),
// each against V0/V_a.
#include <filesystem>

#include "analysis/sweep_outputs.hpp"

namespace crater::analysis {
namespace fs = std::filesystem;

std::vector<std::vector<double>> per_run_rows(const std::vector<RunDirectory>& runs, const std::string& file,
                                              const std::vector<std::string>& columns) {
  std::vector<std::vector<double>> table(columns.size() + 1);
  for (const auto& run : runs) {
    const fs::path p = fs::path(run.path) / "plots" / file;
    if (!fs::exists(p)) continue;
    const CsvTable t = read_csv(p.string());
    table[0].push_back(run.parameters.v0_over_va);
    for (std::size_t k = 0; k < columns.size(); ++k) table[k + 1].push_back(t.column(columns[k]).at(0));
  }
  return table;
}

namespace {

// A per-run table gathered into SWEEP/plots/sweep_file, plotted as markers of the columns
// plot_columns (indices into columns) against V0/V_a. False when no run has the table.
bool gather(const std::vector<RunDirectory>& runs, const std::string& run_file, const std::string& sweep_file,
            const std::vector<std::string>& columns, const std::vector<std::size_t>& plot_columns,
            const std::string& title, const std::string& y_label, AnalysisOutput& out) {
  const auto rows = per_run_rows(runs, run_file, columns);
  if (rows[0].empty()) return false;
  std::vector<std::string> names = {"v0_over_va"};
  names.insert(names.end(), columns.begin(), columns.end());
  out.table(sweep_file + ".csv", names, rows);
  LinePlot p = line_plot(sweep_file + ".png", title, "V0/V_a (-)", y_label);
  p.log_x = true;
  for (std::size_t k = 0; k < plot_columns.size(); ++k)
    p.series.push_back(markers(columns[plot_columns[k]], rows[0], rows[plot_columns[k] + 1], palette_colour(k)));
  out.line_plots.push_back(p);
  return true;
}

}  // namespace

void run_measure_tables(const std::vector<RunDirectory>& runs, AnalysisOutput& out) {
  // Which bed each run stands on (its scene.toml: [grains] seed, or the bed's file): the
  // realisations the intervals over beds come from.
  std::vector<std::vector<std::string>> beds;
  for (const auto& run : runs) {
    const fs::path path(run.path);  // named as sweep/run: unique when several sweeps are pooled
    beds.push_back({(path.parent_path().filename() / path.filename()).string(),
                    format("%.10g", run.parameters.v0_over_va), run.parameters.bed,
                    format("%.10g", run.parameters.bed_seed)});
  }
  out.text_table("realisations.csv", {"run", "v0_over_va", "bed", "bed_seed"}, beds);
  if (!gather(runs, "stop_and_go_summary.csv", "stop_and_go_sweep",
              {"bed_seed", "spells", "total_duration_s", "first_start_depth_m", "last_end_depth_m"}, {1},
              "Stop-and-go spells per run", "spells with F < m g while moving down (-)", out))
    out.note("stop and go against V0/V_a skipped: no run has stop_and_go_summary.csv");
  if (!gather(runs, "wall_intruder_correlation.csv", "wall_intruder_correlation_sweep",
              {"bed_seed", "zero_lag_correlation", "best_lag_correlation", "best_lag_s", "lag_speed_m_per_s",
               "lag_speed_over_grain_wave_speed", "pulse_amplitude_correlation", "paired_pulses", "pulse_speed_m_per_s",
               "pulse_speed_over_grain_wave_speed"},
              {1, 2, 6}, "Wall force against intruder force: correlation of the fluctuations and of the pulses",
              "correlation coefficient r (-)", out))
    out.note("wall against intruder force against V0/V_a skipped: no run has wall_intruder_correlation.csv");
  if (!gather(runs, "anisotropy_cross_correlation.csv", "anisotropy_cross_correlation_sweep",
              {"b_study", "bed_seed", "t_col_s", "bed_lag_s", "bed_lag_over_tcol", "bed_correlation", "window_lag_s",
               "window_lag_over_tcol", "window_correlation"},
              {4, 7}, "How far the intruder force follows a_n (cross-correlation)",
              "lag of the force behind a_n (t_col)", out))
    out.note("anisotropy cross-correlation against V0/V_a skipped: no run has frames with contacts");
  if (!gather(runs, "bottom_displacement_cycles.csv", "bottom_displacement_sweep",
              {"bed_seed", "largest_abs_displacement_m", "threshold_m", "first_phase", "compression_phases",
               "decompression_phases", "reversals", "cycles"},
              {6, 7}, "Compression/decompression of the bottom layers", "count (-)", out))
    out.note("bottom displacement against V0/V_a skipped: no run has frames with positions");
}

}  // namespace crater::analysis
