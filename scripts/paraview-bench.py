# Frame times in ParaView with the Cycle Shading plugin against ParaView's own surface
# shading (docs/benchmarks.md): a sphere of about 2 x RES^2 triangles, turned a little
# every frame, drawn by each representation in turn after two untimed frames; ParaView's
# own again at the end shows how much the machine drifted during the run.
#   PV_PLUGIN_PATH=build/paraview-plugins/CycleShading pvpython scripts/paraview-bench.py [RES] [FRAMES]
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycleshade_paraview import *  # noqa: E402,F403

res = int(sys.argv[1]) if len(sys.argv) > 1 else 1024
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 30
width, height = 1400, 1100  # as `cycleshade bench`
source = Sphere(Radius=1.0, ThetaResolution=res, PhiResolution=res // 2)
view = make_view(width, height)
display = show_shaded(source, view, 'plugin:default')
set_camera(view, [0.0, 0.0, 3.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 40.0)
triangles = source.GetDataInformation().GetNumberOfCells()
rows = [('ParaView Surface', 'Surface', {}),
        ('Cycle Shading, default, aa off', 'Cycle Shading', {'CyclePatternAntiAliasing': 0}),
        ('Cycle Shading, default, aa on', 'Cycle Shading', {'CyclePatternAntiAliasing': 1}),
        ('Cycle Shading, hatched, aa on', 'Cycle Shading', {'CycleShadingPreset': 'hatched'}),
        ('ParaView Surface, again (the spread of the run)', 'Surface', {})]
print('| representation | triangles | ms/frame | x Surface |')
print('|---|---:|---:|---:|')
base = None
for name, representation, properties in rows:
    display.SetRepresentationType(representation)
    for key, value in properties.items():
        setattr(display, key, value)
    camera = GetActiveCamera()
    for _ in range(2):
        Render(view)
    start = time.perf_counter()
    for _ in range(frames):
        camera.Azimuth(1.0)
        Render(view)
    ms = 1000.0 * (time.perf_counter() - start) / frames
    base = base or ms
    print('| %s | %d | %.1f | %.2f |' % (name, triangles, ms, ms / base))
