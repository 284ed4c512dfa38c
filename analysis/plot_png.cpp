#include "analysis/plot_png.hpp"

#include <vtkAxis.h>
#include <vtkChartHistogram2D.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkColorLegend.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <tuple>

#include "render/headless_context.hpp"

namespace crater::analysis {
namespace {

void save_png(HeadlessContext& ctx, const std::string& path) {
  std::vector<std::uint8_t> rgb;
  ctx.read_rgb(rgb);  // rows top to bottom
  const int w = ctx.width(), h = ctx.height();
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<std::uint8_t*>(image->GetScalarPointer());
  for (int row = 0; row < h; ++row)  // VTK images start at the bottom row
    std::copy_n(&rgb[static_cast<std::size_t>(h - 1 - row) * w * 3], static_cast<std::size_t>(w) * 3,
                dst + static_cast<std::size_t>(row) * w * 3);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(path))
    throw std::runtime_error(path + ": PNG write failed");
}

void style_axis(vtkAxis* axis, const std::string& title) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(16);
  axis->GetLabelProperties()->SetFontSize(13);
}

// Log axes: VTK 9.1's vtkPlotPoints loses its markers on a log-scaled vtkAxis, so the
// data are plotted as log10 on a linear axis whose ticks are labelled in data units
// (1, 2, 5 times each decade; decades only when the range spans more than three).
void log_ticks(vtkAxis* axis, double log_lo, double log_hi) {
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  const bool decades_only = log_hi - log_lo > 3;
  for (int e = static_cast<int>(std::floor(log_lo)); e <= static_cast<int>(std::ceil(log_hi)); ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      if (decades_only && m != 1.0) continue;
      const double v = std::log10(m) + e;
      if (v < log_lo - 1e-9 || v > log_hi + 1e-9) continue;
      char text[32];
      std::snprintf(text, sizeof text, "%g", m * std::pow(10.0, e));
      positions->InsertNextValue(v);
      labels->InsertNextValue(text);
    }
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(log_lo, log_hi);
  axis->SetCustomTickPositions(positions, labels);
}

// Points a log axis cannot show (<= 0) are left out.
vtkSmartPointer<vtkTable> series_table(const PlotSeries& s, bool log_x, bool log_y) {
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("x");
  y->SetName(s.name.c_str());
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    if ((log_x && !(s.x[i] > 0)) || (log_y && !(s.y[i] > 0))) continue;
    x->InsertNextValue(log_x ? std::log10(s.x[i]) : s.x[i]);
    y->InsertNextValue(log_y ? std::log10(s.y[i]) : s.y[i]);
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(x);
  table->AddColumn(y);
  return table;
}

}  // namespace

void write_line_plot_png(const LinePlot& spec, const std::string& path) {
  HeadlessContext ctx(spec.width, spec.height);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(ctx.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(18);
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label);
  style_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_label);
  bool right = false;
  double range[4] = {INFINITY, -INFINITY, INFINITY, -INFINITY};  // log10 x, y of the left-axis data
  std::vector<vtkSmartPointer<vtkTable>> tables;                 // the plots keep pointers to them
  for (const PlotSeries& s : spec.series) {
    tables.push_back(series_table(s, spec.log_x, spec.log_y));
    if (tables.back()->GetNumberOfRows() == 0) continue;
    for (vtkIdType r = 0; r < tables.back()->GetNumberOfRows(); ++r)
      for (int k = 0; k < 2; ++k) {
        const double v = tables.back()->GetValue(r, k).ToDouble();
        if (k == 1 && s.right_axis) continue;
        range[2 * k] = std::min(range[2 * k], v);
        range[2 * k + 1] = std::max(range[2 * k + 1], v);
      }
    vtkPlot* plot = chart->AddPlot(s.points ? vtkChart::POINTS : vtkChart::LINE);
    plot->SetInputData(tables.back(), 0, 1);
    plot->SetColor(s.colour[0], s.colour[1], s.colour[2], 255);
    plot->SetWidth(s.points ? 1.0f : 2.0f);
    plot->SetLabel(s.name);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot)) {  // vtkPlotLine is one too
      points->SetMarkerStyle(s.points ? vtkPlotPoints::CIRCLE : vtkPlotPoints::NONE);
      points->SetMarkerSize(9);
    }
    if (s.right_axis) {
      chart->SetPlotCorner(plot, 1);  // bottom x, right y
      right = true;
    }
  }
  if (right) style_axis(chart->GetAxis(vtkAxis::RIGHT), spec.y_right_label);
  // Pad the log ranges by 5% of a decade span so end points are not on the frame.
  auto pad = [](double lo, double hi) {
    const double d = std::max(0.05 * (hi - lo), 0.02);
    return std::pair{lo - d, hi + d};
  };
  if (spec.log_x && range[0] <= range[1]) {
    auto [lo, hi] = pad(range[0], range[1]);
    log_ticks(chart->GetAxis(vtkAxis::BOTTOM), lo, hi);
  }
  if (spec.log_y && range[2] <= range[3]) {
    auto [lo, hi] = pad(range[2], range[3]);
    log_ticks(chart->GetAxis(vtkAxis::LEFT), lo, hi);
  }
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(spec.legend_left ? vtkChartLegend::LEFT : vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(13);
  ctx.window()->Render();
  if (!ctx.initialised()) throw std::runtime_error("off-screen OpenGL context did not initialise for " + path);
  save_png(ctx, path);
}

void write_heat_map_png(const HeatMap& spec, const std::string& path) {
  if (spec.nx == 0 || spec.ny == 0 || spec.values.size() != spec.nx * spec.ny)
    throw std::invalid_argument(path + ": heat map has no cells");
  HeadlessContext ctx(spec.width, spec.height);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(ctx.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkImageData> image;
  image->SetDimensions(static_cast<int>(spec.nx), static_cast<int>(spec.ny), 1);
  const double dx = (spec.x_hi - spec.x_lo) / spec.nx, dy = (spec.y_hi - spec.y_lo) / spec.ny;
  image->SetOrigin(spec.x_lo, spec.y_lo, 0);  // cell (0, 0) starts at the lower-left corner
  image->SetSpacing(dx, dy, 1);
  image->AllocateScalars(VTK_DOUBLE, 1);
  double hi = 0;
  for (std::size_t i = 0; i < spec.values.size(); ++i) {
    static_cast<double*>(image->GetScalarPointer())[i] = spec.values[i];
    hi = std::max(hi, spec.values[i]);
  }
  if (!(hi > 0)) hi = 1;
  // Perceptual ramp: white (nothing dissipated) through orange to dark red.
  vtkNew<vtkColorTransferFunction> colours;
  colours->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  colours->AddRGBPoint(0.25 * hi, 0.99, 0.73, 0.39);
  colours->AddRGBPoint(0.6 * hi, 0.89, 0.29, 0.20);
  colours->AddRGBPoint(hi, 0.40, 0.0, 0.05);
  vtkNew<vtkChartHistogram2D> chart;
  view->GetScene()->AddItem(chart);
  chart->SetInputData(image);
  chart->SetTransferFunction(colours);
  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(18);
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label);
  style_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_label);
  // The image spans exactly the grid (cell i covers [x_lo + i dx, x_lo + (i+1) dx]).
  for (auto [which, lo, hi] :
       {std::tuple{vtkAxis::BOTTOM, spec.x_lo, spec.x_hi}, std::tuple{vtkAxis::LEFT, spec.y_lo, spec.y_hi}}) {
    chart->GetAxis(which)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(which)->SetRange(lo, hi);
  }
  chart->SetShowLegend(true);
  // The histogram chart's legend is a colour bar (vtkColorLegend).
  if (auto* legend = vtkColorLegend::SafeDownCast(chart->GetLegend())) legend->SetTitle(spec.value_label);
  ctx.window()->Render();
  if (!ctx.initialised()) throw std::runtime_error("off-screen OpenGL context did not initialise for " + path);
  save_png(ctx, path);
}

std::vector<std::string> draw_plots(const AnalysisOutput& out) {
  std::vector<std::string> written;
  for (const auto& p : out.line_plots) {
    written.push_back((std::filesystem::path(out.directory) / p.file).string());
    write_line_plot_png(p, written.back());
  }
  for (const auto& h : out.heat_maps) {
    written.push_back((std::filesystem::path(out.directory) / h.file).string());
    write_heat_map_png(h, written.back());
  }
  return written;
}

}  // namespace crater::analysis
