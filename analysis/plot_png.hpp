#pragma once
// Drawing the analysis plots to PNG off-screen: VTK charts (vtkContextView + vtkChartXY,
// vtkChartHistogram2D for heat maps) on render's headless EGL context, no X server.
#include <string>

#include "analysis/analysis_output.hpp"
#include "analysis/plot_spec.hpp"

namespace crater::analysis {

// Each writes an RGB PNG of the spec's width x height; throws std::runtime_error on a
// context or write failure.
void write_line_plot_png(const LinePlot& plot, const std::string& path);
void write_heat_map_png(const HeatMap& map, const std::string& path);

// Draws every plot of out into out.directory; returns the paths written.
std::vector<std::string> draw_plots(const AnalysisOutput& out);

}  // namespace crater::analysis
