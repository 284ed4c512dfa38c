#include "render/scale_bar.hpp"

#include <cmath>
#include <cstdio>

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>

namespace crater {

ScaleBar::ScaleBar(vtkRenderer* renderer, bool dark_background, int font_px) {
  line_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(2);
  line_->SetPoints(points);
  vtkNew<vtkCellArray> lines;
  const vtkIdType ids[2] = {0, 1};
  lines->InsertNextCell(2, ids);
  line_->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(line_);
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  const double c = dark_background ? 1.0 : 0.0;
  actor_->GetProperty()->SetColor(c, c, c);
  actor_->GetProperty()->SetLineWidth(4);
  actor_->GetProperty()->LightingOff();
  label_ = vtkSmartPointer<vtkTextActor>::New();
  label_->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  label_->GetTextProperty()->SetColor(c, c, c);
  label_->GetTextProperty()->SetFontSize(font_px);
  label_->GetTextProperty()->SetVerticalJustificationToBottom();
  renderer->AddActor(actor_);
  renderer->AddActor2D(label_);
}

double ScaleBar::round_length(double visible_width) {
  const double target = visible_width / 4;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= target) return m * decade;
  return decade;
}

void ScaleBar::place(const VisibleRect& shown, const FrameGeometry& g) {
  actor_->SetVisibility(shown.orthographic);
  label_->SetVisibility(shown.orthographic);
  if (!shown.orthographic) return;
  const double width = shown.h1 - shown.h0, height = shown.v1 - shown.v0;
  const double length = round_length(width);
  double a[3] = {0, 0, 0}, b[3];
  a[g.horizontal] = shown.h0 + 0.04 * width;
  a[g.vertical] = shown.v0 + 0.5 * shown.bottom_band * height;
  // In front of every grain and stick (camera-side along the depth axis).
  a[g.depth] = g.axis_point[g.depth] * (g.depth == 2 ? 0 : 1) + ViewCamera::toward_camera(g) * 20 * g.d_p;
  b[0] = a[0]; b[1] = a[1]; b[2] = a[2];
  b[g.horizontal] += length;
  line_->GetPoints()->SetPoint(0, a);
  line_->GetPoints()->SetPoint(1, b);
  line_->GetPoints()->Modified();
  line_->Modified();
  std::snprintf(text_, sizeof text_, "%g m = %.3g D", length, length / g.d_p);
  label_->SetInput(text_);
  double at[3] = {a[0], a[1], a[2]};
  at[g.vertical] += 0.01 * height;
  label_->GetPositionCoordinate()->SetValue(at);
}

}  // namespace crater
