#pragma once
// What `crater render` and VideoSink draw and how: views, frame size, scales. Every
// field is validated by validate() before any work starts (InputError, exit 2).
// Lengths in metres, times in seconds, unless a field says otherwise.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/scene.hpp"
#include "sim/snapshot.hpp"

namespace crater {

enum class ViewKind { force_chains, displacement, velocity, quantity, photoelastic };

// "force-chains|displacement|velocity|quantity|photoelastic"; throws InputError naming
// `option` and the allowed names.
ViewKind parse_view_kind(const std::string& name, const std::string& option);
const char* view_kind_name(ViewKind kind);
// The fields a view needs in a snapshot (for a SnapshotSink's fields()).
SnapshotFields view_fields(ViewKind kind, const std::string& quantity);

enum class CameraMode { bed, follow };

struct RenderOptions {
  std::vector<ViewKind> views{ViewKind::force_chains};  // side by side, left to right
  int width = 1920, height = 1080;   // pixels, even (H.264 yuv420p needs even sizes)
  int fps = 30;                      // video frames per second, 1..240
  double magnify = 40.0;             // displacement arrows: length = magnify * |u|, > 0
  double threshold = 0.0;            // force chains: contacts with f/<f> below are not drawn, >= 0
  std::string quantity = "speed";    // quantity view: speed | dissipated | pressure
  bool log_scale = false;            // quantity view: logarithmic colour scale (pulse fronts)
  CameraMode camera = CameraMode::bed;
  double follow_height = 40.0;       // follow camera: visible height in grain diameters D_p
  double slab = 0.0;                 // 3D: thickness of the slab through the intruder axis
                                     // in D_p; 0 = whole bed
  // Optional region of interest in the view plane (horizontal, vertical), metres;
  // empty (lo >= hi) = whole bed. Displacement arrows are drawn only inside it and the
  // camera frames it.
  double region_h0 = 0, region_h1 = 0, region_v0 = 0, region_v1 = 0;
  // If > 0: the region is the full bed width from the wall up to this fraction of the bed
  // height, fixed at the first frame (the study's "near the bottom"), 0..1.
  double bottom_fraction = 0.0;
  double fringe = 2.0;               // photoelastic: fringe stress in units of <sigma1 - sigma2>, > 0
  std::string title;                 // shown top-left of the frame; empty = run name or none
  std::string preset = kDefaultX264Preset;  // x264 preset (kX264Presets in sim/scene.hpp)

  bool has_region() const { return region_h1 > region_h0 && region_v1 > region_v0; }
  // Text in proportion to the frame: px is the size in a 720-pixel-high frame (the stills'
  // size), scaled with the height, 11 pixels at least (legible), so that a 360-pixel
  // frame's title does not run into the view's label and a 1080p frame's is not small.
  int font_px(int px) const { return std::max(11, static_cast<int>(std::lround(px * height / 720.0))); }
  // Throws InputError naming the option (as `crater render` spells it) and what is allowed.
  void validate() const;
};

// "1920x1080" -> width, height; throws InputError for anything else or odd/too small sizes.
void parse_frame_size(const std::string& text, int& width, int& height);

}  // namespace crater
