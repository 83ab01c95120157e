# The motorbike case in ParaView: its body shaded as a surface and ParaView's own
# StreamTracer lines through the solver's cells shaded as lines (docs/paraview.md), each by
# a preset file or the Cycle Shading plugin (SPEC: cycleshade_paraview.is_plugin), for
# docs/images/ (scripts/make-readme-images) and tests/paraview/paraview_test.cpp.
#   paraview-streamlines.py CELLS.vtu SURFACE.stl SURFACE_SPEC LINES_SPEC OUT.png WIDTH HEIGHT
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycleshade_paraview import *  # noqa: E402,F403

cells, surface, surface_spec, lines_spec, out = sys.argv[1:6]
width, height = int(sys.argv[6]), int(sys.argv[7])
tracer = StreamTracer(Input=XMLUnstructuredGridReader(FileName=[cells]), SeedType='Line')
tracer.Vectors = ['POINTS', 'U']
tracer.SeedType.Point1 = [-0.5, 0.0, 0.1]
tracer.SeedType.Point2 = [-0.5, 0.0, 1.3]
tracer.SeedType.Resolution = 40
tracer.MaximumStreamlineLength = 4.0
tangents = with_tangents(tracer, lines_spec, 'U/mag(U)')
body = GenerateSurfaceNormals(Input=ExtractSurface(Input=OpenDataFile(surface)))
view = make_view(width, height)
show_shaded(body, view, surface_spec)
show_shaded(tangents, view, lines_spec, line_width=2.0)
set_camera(view, [2.6, -3.2, 1.8], [1.0, 0.0, 0.6], [0, 0, 1], 30.0)
print("lines %d" % tracer.GetDataInformation().GetNumberOfCells())
save(view, out, width, height)
