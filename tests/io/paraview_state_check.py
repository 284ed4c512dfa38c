# Runs a crater VTU series' state script as a user does (crater_state.py --screenshot
# OUT.png) in ParaView's own Python, then reports what the state built and where world
# points land in the screenshot, for tests/io/paraview_state_test.cpp to check against the
# pixels. Usage (ParaView's modules on PYTHONPATH, under xvfb-run):
#   python3 paraview_state_check.py STATE.py OUT.png POINTS.txt REPORT.txt
# POINTS.txt: one "x y z" world point (m) per line. REPORT.txt: "key value..." lines.
import runpy
import sys

state, screenshot, points_path, report_path = sys.argv[1:5]

from paraview.simple import *  # noqa: E402,F403
from vtkmodules.vtkRenderingCore import vtkCoordinate  # noqa: E402

WIDTH, HEIGHT = 1920, 1080
view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [WIDTH, HEIGHT]  # the screenshot's size: the projection below is the screenshot's

sys.argv = [state, '--screenshot', screenshot]
runpy.run_path(state, run_name='__main__')

lines = []
for name in ('grains', 'force chains', 'force chain tubes'):
    info = FindSource(name).GetDataInformation()
    lines.append('%s %d %d' % (name.replace(' ', '_'), info.GetNumberOfPoints(), info.GetNumberOfCells()))
grains_display = GetDisplayProperties(FindSource('grains'), view)
lines.append('grains_representation %s' % str(grains_display.Representation).strip("'").replace(' ', '_'))
lines.append('grains_scale_array %s' % str(grains_display.SetScaleArray[1]))
tubes = FindSource('force chain tubes')
lines.append('tubes_radius_array %s' % str(tubes.Scalars[1]))
bar = GetScalarBar(GetColorTransferFunction('f_over_mean'), view)
lines.append('colour_bar_visible %d' % int(bar.Visibility))
lines.append('colour_bar_title %s' % str(bar.Title))

renderer = view.GetRenderer()
coordinate = vtkCoordinate()
coordinate.SetCoordinateSystemToWorld()
with open(points_path) as f:
    for line in f:
        x, y, z = (float(v) for v in line.split())
        coordinate.SetValue(x, y, z)
        column, row = coordinate.GetComputedDoubleDisplayValue(renderer)[:2]
        lines.append('pixel %.3f %.3f' % (column, HEIGHT - 1 - row))  # row 0 at the top, as in the PNG

with open(report_path, 'w') as f:
    f.write('\n'.join(lines) + '\n')
