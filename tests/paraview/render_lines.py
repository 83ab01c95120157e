# Renders field lines that `cycleshade streamlines` wrote (a .vtp with its unit tangents as
# the Float32 array "tangent") in ParaView with a cycleshade lines preset or the Cycle
# Shading plugin (SPEC: cycleshade_paraview.is_plugin). The lines' normals become their
# tangents (a Calculator of "tangent", or the plugin's Line Tangents filter), so that VTK
# lights the lines and hands our shader T as its normal. For paraview_test.cpp.
#   render_lines.py LINES.vtp SPEC OUT.png WIDTH HEIGHT EYE TARGET UP FOV LINE_WIDTH [raw] [tubes]
# raw: the lines as read, without their tangents as normals; tubes: Render Lines As Tubes.
# FOV: the vertical angle in degrees, or parallel:S for a parallel projection S world units
# from the centre to the top.
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts'))
from cycleshade_paraview import *  # noqa: E402,F403

lines, spec, out = sys.argv[1], sys.argv[2], sys.argv[3]
width, height = int(sys.argv[4]), int(sys.argv[5])
tangents = XMLPolyDataReader(FileName=[lines])
if 'raw' not in sys.argv[11:]:
    tangents = with_tangents(tangents, spec, 'tangent')
view = make_view(width, height)
display = show_shaded(tangents, view, spec, line_width=float(sys.argv[10]))
display.RenderLinesAsTubes = int('tubes' in sys.argv[11:])
set_camera(view, vec3(sys.argv[6]), vec3(sys.argv[7]), vec3(sys.argv[8]), sys.argv[9])
save(view, out, width, height)
