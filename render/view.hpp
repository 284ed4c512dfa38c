#pragma once
// A view: one stage that takes a Snapshot and draws it into its own vtkRenderer (one
// viewport of the frame). The base class owns what every view has: camera, scale bar,
// a label, the intruder; a view adds its layers and fills them in draw().
#include <memory>
#include <string>

#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include "render/frame_geometry.hpp"
#include "render/render_options.hpp"
#include "render/scale_bar.hpp"
#include "render/sphere_layer.hpp"
#include "render/view_camera.hpp"

namespace crater {

class View {
 public:
  View(const RenderOptions& options, int dimension, bool dark_background, const std::string& label);
  virtual ~View() = default;
  View(const View&) = delete;
  View& operator=(const View&) = delete;

  vtkRenderer* renderer() const { return renderer_; }
  // The table the view colours by (the one its colour bar shows); null if none.
  vtkLookupTable* colour_table() const;
  // Draws the frame; aspect = viewport width / height in pixels.
  void update(const Snapshot& s, const FrameGeometry& g, double aspect);
  ViewCamera& camera() { return camera_; }
  const ViewCamera& camera() const { return camera_; }

 protected:
  virtual void draw(const Snapshot& s, const FrameGeometry& g) = 0;
  void add_colour_bar(vtkLookupTable* table, const std::string& title);
  bool flat() const { return dimension_ == 2; }
  // Offset (m, 3 doubles) that moves a layer toward the camera by `distance` (orthographic
  // views), so chains and arrows lie on top of the grains; zero in perspective 3D.
  void toward_camera(const FrameGeometry& g, double distance, double out[3]) const;
  // Grains (not the intruder) that the view shows, drawn into `layer` with `scalar[i]`
  // (or 0 if scalar is null).
  static void fill_grains(SphereLayer& layer, const Snapshot& s, const FrameGeometry& g, const float* scalar);

  const RenderOptions options_;
  const int dimension_;
  vtkSmartPointer<vtkRenderer> renderer_;

 private:
  ViewCamera camera_;
  std::unique_ptr<ScaleBar> scale_bar_;
  vtkSmartPointer<vtkTextActor> label_;
  vtkSmartPointer<vtkScalarBarActor> colour_bar_;
  vtkSmartPointer<vtkLookupTable> intruder_table_;
  std::unique_ptr<SphereLayer> intruder_;
};

// One factory per view kind (each in its own file).
std::unique_ptr<View> make_force_chain_view(const RenderOptions& o, int dimension);
std::unique_ptr<View> make_displacement_view(const RenderOptions& o, int dimension);
std::unique_ptr<View> make_velocity_view(const RenderOptions& o, int dimension);
std::unique_ptr<View> make_quantity_view(const RenderOptions& o, int dimension);
std::unique_ptr<View> make_photoelastic_view(const RenderOptions& o, int dimension);
std::unique_ptr<View> make_view(ViewKind kind, const RenderOptions& o, int dimension);

}  // namespace crater
