# crater_analysis: the observables of DESIGN.md section 1 (docs/analysis.md), fits and
# the tables and plots of `crater analyze`.
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(crater_analysis
  statistics.cpp
  linear_fit.cpp
  power_law_fit.cpp
  fabric_tensor.cpp
  time_series.cpp
  arrival_detection.cpp
  drag_law_test.cpp
  energy_budget.cpp
  dissipation_map.cpp
  csv_table.cpp
  run_directory.cpp
  intruder_motion.cpp
  analysis_output.cpp
  frame_analysis.cpp
  analyze_run.cpp
  analyze_sweep.cpp
  plot_png.cpp
  early_peak_force.cpp
  early_peak_outputs.cpp
  scaling_over_realisations.cpp
  early_peak_scaling_outputs.cpp
  stop_and_go.cpp
  stop_and_go_outputs.cpp
  cross_correlation.cpp
  force_pulses.cpp
  wall_correlation_outputs.cpp
  intruder_window.cpp
  bottom_displacement.cpp
  sign_phases.cpp
  peak_transient.cpp
  drag_law_leave_one_out.cpp
  drag_law_outputs.cpp
  run_measure_tables.cpp
)
target_link_libraries(crater_analysis PUBLIC crater_sim crater_render Eigen3::Eigen ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS crater_analysis MODULES ${VTK_LIBRARIES})
