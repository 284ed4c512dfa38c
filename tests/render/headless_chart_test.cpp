// HeadlessContext also serves VTK charts (analysis plots): a vtkContextView drawn into its
// window produces a picture with the plotted line in it.
#include <vector>

#include <gtest/gtest.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>

#include "render/headless_context.hpp"

TEST(HeadlessContext, DrawsAChart) {
  crater::HeadlessContext ctx(400, 300);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(ctx.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  vtkNew<vtkTable> table;
  vtkNew<vtkFloatArray> x, y;
  x->SetName("t");
  y->SetName("F");
  table->AddColumn(x);
  table->AddColumn(y);
  table->SetNumberOfRows(50);
  for (int k = 0; k < 50; ++k) {
    table->SetValue(k, 0, k * 0.1);
    table->SetValue(k, 1, (k * 0.1) * (k * 0.1));
  }
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 1);
  line->SetColor(255, 0, 0, 255);
  line->SetWidth(3);
  ctx.window()->Render();
  std::vector<std::uint8_t> rgb;
  ctx.read_rgb(rgb);
  int red = 0;
  for (std::size_t k = 0; k + 2 < rgb.size(); k += 3) red += rgb[k] > 200 && rgb[k + 1] < 80 && rgb[k + 2] < 80;
  EXPECT_GT(red, 100) << "the red curve is missing";
}
