# A model in ParaView with one of cycleshade's shader-replacement presets, for the pictures
# in docs/paraview.md (scripts/make-readme-images runs it with pvpython).
#   paraview-screenshot.py MODEL PRESET.json OUT.png WIDTH HEIGHT EYE_X,Y,Z TARGET_X,Y,Z UP_X,Y,Z
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycleshade_paraview import *  # noqa: E402,F403

model, preset, out = sys.argv[1], sys.argv[2], sys.argv[3]
width, height = int(sys.argv[4]), int(sys.argv[5])
normals = GenerateSurfaceNormals(Input=ExtractSurface(Input=OpenDataFile(model)))
normals.FeatureAngle = 60.0
view = make_view(width, height)
show_shaded(normals, view, preset)
set_camera(view, vec3(sys.argv[6]), vec3(sys.argv[7]), vec3(sys.argv[8]), 30.0)
save(view, out, width, height)
