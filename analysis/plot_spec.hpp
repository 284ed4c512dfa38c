#pragma once
// What a plot shows, independent of how it is drawn: the analysis builds these next to
// its CSV tables, plot_png.cpp draws them off-screen with VTK charts.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace crater::analysis {

using Rgb = std::array<std::uint8_t, 3>;

// Series colours, in order (distinct, saturated: tests look for these pixels).
inline const std::vector<Rgb>& plot_palette() {
  static const std::vector<Rgb> k = {{31, 119, 180}, {214, 39, 40},   {44, 160, 44}, {255, 127, 14}, {148, 103, 189},
                                     {23, 190, 207}, {227, 119, 194}, {140, 86, 75}, {188, 189, 34}, {127, 127, 127}};
  return k;
}
inline Rgb palette_colour(std::size_t i) { return plot_palette()[i % plot_palette().size()]; }

struct PlotSeries {
  std::string name;  // legend entry
  std::vector<double> x, y;
  Rgb colour{0, 0, 0};
  bool points = false;      // markers instead of a line
  bool right_axis = false;  // plotted against the right-hand y axis
};

struct LinePlot {
  std::string file;  // PNG file name under plots/
  std::string title;
  std::string x_label, y_label, y_right_label;  // with units, e.g. "time (s)"
  bool log_x = false, log_y = false;
  bool legend_left = false;  // legend in the top-left corner (for rising data)
  std::vector<PlotSeries> series;
  int width = 900, height = 600;  // pixels
};

// A plot with its file, title and axis labels; series and options are added after.
inline LinePlot line_plot(std::string file, std::string title, std::string x_label, std::string y_label) {
  LinePlot p;
  p.file = std::move(file);
  p.title = std::move(title);
  p.x_label = std::move(x_label);
  p.y_label = std::move(y_label);
  return p;
}

// A series drawn as a line (against the right axis if right_axis) or as markers.
inline PlotSeries curve(std::string name, std::vector<double> x, std::vector<double> y, Rgb colour,
                        bool right_axis = false) {
  return {std::move(name), std::move(x), std::move(y), colour, false, right_axis};
}
inline PlotSeries markers(std::string name, std::vector<double> x, std::vector<double> y, Rgb colour) {
  return {std::move(name), std::move(x), std::move(y), colour, true, false};
}

struct HeatMap {
  std::string file;
  std::string title;
  std::string x_label, y_label, value_label;
  std::size_t nx = 0, ny = 0;
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  std::vector<double> values;  // values[iy * nx + ix]
  int width = 900, height = 700;
};

}  // namespace crater::analysis
