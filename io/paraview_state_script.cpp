// The ParaView state script's text. Written once per run; paths are found relative to
// the script so the vtu/ directory can be moved.
#include "io/paraview_state_script.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace crater {

namespace {

// Placeholders: @DIR@ (absolute directory at writing time, used when ParaView runs the
// state without __file__), @TWO_D@ (True/False), @TUBE_RADIUS@ (m).
constexpr const char* kScript = R"PY(# ParaView state for a crater VTU series (written by crater; ParaView 5.11).
# Grains: Point Gaussian spheres of radius `radius`, coloured by `speed`.
# Force chains: contact line cells (cell_kind 1 grain-grain, 2 wall) as tubes whose
# radius grows linearly with `f_over_mean` = |f| / mean |f| of the frame.
# Use: File > Load State... (this file, "Python state file"), or without a display
#   xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" python3 crater_state.py --screenshot out.png
# with ParaView's Python modules on PYTHONPATH (crater's docs/output.md: "Opening it in
# ParaView"; not pvpython beside python3-vtk9). 2D runs are seen along -z, 3D runs from the
# side (along +y, z up); the first frame shows.
import os
import sys

import paraview
paraview.compatibility.major = 5
paraview.compatibility.minor = 11
from paraview.simple import *

TWO_D = @TWO_D@
TUBE_RADIUS = @TUBE_RADIUS@      # m, tube radius at the weakest contact
TUBE_RADIUS_FACTOR = 8.0         # tube radius at the strongest contact / TUBE_RADIUS


def series_directory():
    try:
        return os.path.dirname(os.path.abspath(__file__))
    except NameError:  # Load State may run the file without __file__
        return r'@DIR@'


def threshold_cells(name, source, array, lower, upper):
    """Cells whose cell-data `array` lies in [lower, upper]."""
    t = Threshold(registrationName=name, Input=source)
    t.Scalars = ['CELLS', array]
    if hasattr(t, 'LowerThreshold'):   # ParaView >= 5.10
        t.LowerThreshold = lower
        t.UpperThreshold = upper
        t.ThresholdMethod = 'Between'
    else:
        t.ThresholdRange = [lower, upper]
    return t


series = PVDReader(registrationName='run.pvd', FileName=os.path.join(series_directory(), 'run.pvd'))
animation = GetAnimationScene()
animation.UpdateAnimationUsingDataTimeSteps()
view = GetActiveViewOrCreate('RenderView')

# Grains (and the intruder, kind 1): the vertex cells.
grains = threshold_cells('grains', series, 'cell_kind', 0, 0)
grains_display = Show(grains, view)
grains_display.SetRepresentationType('Point Gaussian')
grains_display.ShaderPreset = 'Sphere'
grains_display.ScaleByArray = 1
grains_display.SetScaleArray = ['POINTS', 'radius']
grains_display.UseScaleFunction = 0
grains_display.GaussianRadius = 1.0   # sphere radius = 1.0 x `radius`
ColorBy(grains_display, ('POINTS', 'speed'))
grains_display.RescaleTransferFunctionToDataRange(True, False)
GetColorTransferFunction('speed').ApplyPreset('Cool to Warm', True)
grains_display.Opacity = 0.35

# Force chains: contact lines, without those drawn across a periodic boundary. Shrink
# (factor 1) gives each line its own two points, so the cell value f_over_mean becomes
# point data without mixing contacts that share a grain; Tube needs point scalars.
contacts = threshold_cells('contacts', series, 'cell_kind', 1, 2)
chains = threshold_cells('force chains', contacts, 'crosses_periodic', 0, 0)
separate = Shrink(registrationName='own points per contact', Input=chains)
separate.ShrinkFactor = 1.0
at_points = CellDatatoPointData(registrationName='f_over_mean at line ends', Input=separate)
lines = ExtractSurface(registrationName='contact lines', Input=at_points)
tubes = Tube(registrationName='force chain tubes', Input=lines)
tubes.Scalars = ['POINTS', 'f_over_mean']
tubes.VaryRadius = 'By Scalar'
tubes.Radius = TUBE_RADIUS
tubes.RadiusFactor = TUBE_RADIUS_FACTOR
tubes.NumberofSides = 8
tubes_display = Show(tubes, view)
ColorBy(tubes_display, ('POINTS', 'f_over_mean'))
tubes_display.RescaleTransferFunctionToDataRange(True, False)
GetColorTransferFunction('f_over_mean').ApplyPreset('Inferno (matplotlib)', True)
tubes_display.SetScalarBarVisibility(view, True)

if TWO_D:
    view.InteractionMode = '2D'
    view.CameraPosition = [0, 0, 1]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
else:  # from the side (looking along +y), z up: the bed's depth profile
    view.CameraPosition = [0, -1, 0]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
SetActiveSource(tubes)
view.ResetCamera()
Render(view)

arguments = getattr(sys, 'argv', [])
if '--screenshot' in arguments[:-1]:
    SaveScreenshot(arguments[arguments.index('--screenshot') + 1], view, ImageResolution=[1920, 1080])
)PY";

void replace_all(std::string& text, const std::string& key, const std::string& value) {
  for (auto pos = text.find(key); pos != std::string::npos; pos = text.find(key, pos + value.size()))
    text.replace(pos, key.size(), value);
}

}  // namespace

void write_paraview_state_script(const std::string& dir, const ParaviewStateOptions& options) {
  std::string text = kScript;
  char radius[32];
  std::snprintf(radius, sizeof radius, "%.6g", 0.15 * options.grain_radius);
  replace_all(text, "@TWO_D@", options.dimension == 2 ? "True" : "False");
  replace_all(text, "@TUBE_RADIUS@", radius);
  replace_all(text, "@DIR@", std::filesystem::absolute(dir).string());
  const std::string path = (std::filesystem::path(dir) / "crater_state.py").string();
  std::ofstream out(path, std::ios::trunc);
  if (!(out << text) || !out.flush()) throw std::runtime_error(path + ": cannot write the ParaView state script");
}

}  // namespace crater
