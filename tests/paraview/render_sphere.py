# Renders the unit sphere in ParaView shaded by a cycleshade preset file (Shader
# Replacements) or the Cycle Shading plugin (SPEC: cycleshade_paraview.is_plugin), from the
# camera of cycleshade's `sphere` scene (eye (0, 0, 3.5), 40 degrees), for
# paraview_test.cpp. Works in pvpython, in `mpirun -np N pvbatch`, where each rank makes
# its piece of the sphere and IceT composites them, and as a client of a pvserver.
#   render_sphere.py SPEC OUT.png WIDTH HEIGHT [by-rank] [server=HOST:PORT] [remote=on|off]
#                    [camera=EYE] [then=PROPERTY=VALUE]
# by-rank: coloured by the rank that drew each piece (red rank 0, blue rank 1), which the
# preset's base takes as its tint. server: connect to a pvserver first; remote: render on
# the server (on) or deliver the geometry and render in the client (off). camera: the eye
# (x,y,z; default 0,0,3.5), looking at the centre with y up. then: sets a string property
# of the display after the first frames and draws again (a GUI user's change).
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts'))
from cycleshade_paraview import *  # noqa: E402,F403

spec, out, width, height = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
options = sys.argv[5:]
for o in options:
    if o.startswith('server='):
        host, port = o[len('server='):].split(':')
        Connect(host, int(port))
    if o.startswith('remote='):
        # Render on the server always (threshold 0 MB) or never (a threshold no data reaches).
        GetSettingsProxy('RenderViewSettings').RemoteRenderThreshold = 0.0 if o == 'remote=on' else 1e9
source = Sphere(Radius=1.0, ThetaResolution=512, PhiResolution=256)
by_rank = 'by-rank' in options
if by_rank:
    source = ProcessIdScalars(Input=source)  # ParaView 5.11's name (ProcessIds from 5.12)
view = make_view(width, height)
display = show_shaded(source, view, spec, solid=not by_rank)
if by_rank:
    ColorBy(display, ('POINTS', 'ProcessId'))
    lut = GetColorTransferFunction('ProcessId')
    lut.RGBPoints = [0.0, 1.0, 0.3, 0.3, 1.0, 0.3, 0.3, 1.0]
    lut.RescaleTransferFunction(0.0, 1.0)
    display.MapScalars = 1
eye = [vec3(o[len('camera='):]) for o in options if o.startswith('camera=')] or [[0.0, 0.0, 3.5]]
set_camera(view, eye[0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 40.0)
for o in options:
    if o.startswith('then='):
        name, value = o[len('then='):].split('=')
        setattr(display, name, value)
        Render(view)
save(view, out, width, height)
