#pragma once
// A horizontal bar of a round length (1, 2 or 5 x 10^k m, about a fifth of the visible
// width) at the bottom left of an orthographic view, labelled in metres and grain
// diameters. Hidden in perspective views, where no single length holds.
#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include "render/frame_geometry.hpp"
#include "render/view_camera.hpp"

namespace crater {

class ScaleBar {
 public:
  ScaleBar(vtkRenderer* renderer, bool dark_background, int font_px);  // label size, pixels
  void place(const VisibleRect& shown, const FrameGeometry& g);
  // The round length for a visible width (m): 1, 2 or 5 x 10^k, at most width / 4.
  static double round_length(double visible_width);

 private:
  vtkSmartPointer<vtkPolyData> line_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkTextActor> label_;
  char text_[96] = {};
};

}  // namespace crater
