#include "render/render_options.hpp"

#include <cstdio>
#include <string>

#include "sim/scene.hpp"

namespace crater {

namespace {
constexpr const char* kViewNames = "force-chains, displacement, velocity, quantity, photoelastic";
// Pixels; the same limits as a scene's [[video]] width/height (sim/scene_schema.cpp): 8K UHD.
constexpr int kMinSide = 16, kMaxWidth = 7680, kMaxHeight = 4320;
}  // namespace

ViewKind parse_view_kind(const std::string& name, const std::string& option) {
  if (name == "force-chains") return ViewKind::force_chains;
  if (name == "displacement") return ViewKind::displacement;
  if (name == "velocity") return ViewKind::velocity;
  if (name == "quantity") return ViewKind::quantity;
  if (name == "photoelastic") return ViewKind::photoelastic;
  throw InputError(option + ": unknown view '" + name + "'; allowed: " + kViewNames);
}

const char* view_kind_name(ViewKind kind) {
  switch (kind) {
    case ViewKind::force_chains: return "force-chains";
    case ViewKind::displacement: return "displacement";
    case ViewKind::velocity: return "velocity";
    case ViewKind::quantity: return "quantity";
    case ViewKind::photoelastic: return "photoelastic";
  }
  return "?";
}

SnapshotFields view_fields(ViewKind kind, const std::string& quantity) {
  SnapshotFields f;
  switch (kind) {
    case ViewKind::force_chains: f.contacts = true; break;
    case ViewKind::displacement: f.displacements = true; break;
    case ViewKind::velocity: f.velocities = true; break;
    case ViewKind::photoelastic: f.contacts = true; break;
    case ViewKind::quantity:
      if (quantity == "speed") f.velocities = true;
      if (quantity == "dissipated") f.dissipation = true;
      if (quantity == "pressure") f.contacts = true;
      break;
  }
  return f;
}

void parse_frame_size(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2)
    throw InputError("--size: '" + text + "' is not WIDTHxHEIGHT (for example 1920x1080)");
  width = w;
  height = h;
  RenderOptions probe;
  probe.width = w;
  probe.height = h;
  probe.validate();
}

void RenderOptions::validate() const {
  auto size_error = [&](const std::string& why) {
    return InputError("--size: " + std::to_string(width) + "x" + std::to_string(height) + " " + why);
  };
  if (width < kMinSide || height < kMinSide || width > kMaxWidth || height > kMaxHeight)
    throw size_error("is out of range; width must be " + std::to_string(kMinSide) + ".." + std::to_string(kMaxWidth) +
                     " and height " + std::to_string(kMinSide) + ".." + std::to_string(kMaxHeight) + " pixels");
  if (width % 2 || height % 2)
    throw size_error("has an odd side; H.264 yuv420p needs even width and height");
  if (views.empty()) throw InputError(std::string("--view: at least one view is needed; allowed: ") + kViewNames);
  if (fps < 1 || fps > 240) throw InputError("--fps: " + std::to_string(fps) + " is out of range 1..240");
  if (!is_x264_preset(preset)) throw InputError("--preset: '" + preset + "' is not an x264 preset; allowed: " + kX264Presets);
  if (!(magnify > 0)) throw InputError("--magnify: must be > 0 (the study uses 40)");
  if (!(threshold >= 0)) throw InputError("--threshold: must be >= 0 (a fraction of the mean force <f>)");
  if (quantity != "speed" && quantity != "dissipated" && quantity != "pressure")
    throw InputError("--quantity: unknown quantity '" + quantity + "'; allowed: speed, dissipated, pressure");
  if (!(slab >= 0)) throw InputError("--slab: must be >= 0 grain diameters (0 = whole bed)");
  if (!(follow_height > 0)) throw InputError("--follow-height: must be > 0 grain diameters");
  if (!(bottom_fraction >= 0 && bottom_fraction <= 1))
    throw InputError("--bottom: must be a fraction of the bed height in 0..1 (0 = off)");
  if (region_h1 < region_h0 || region_v1 < region_v0)
    throw InputError("--region: H0,H1,V0,V1 must have H0 < H1 and V0 < V1 (metres)");
  if (!(fringe > 0)) throw InputError("--fringe: must be > 0 (in units of the mean <sigma1 - sigma2>)");
}

}  // namespace crater
