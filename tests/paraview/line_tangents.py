# Prints the point normals that the Cycle Shading plugin's Line Tangents filter gives the
# lines of a .vtp, one "tangent X Y Z" line per point, for paraview_test.cpp.
#   line_tangents.py LINES.vtp
import sys

from paraview.simple import LineTangents, XMLPolyDataReader
from paraview import servermanager

lines = servermanager.Fetch(LineTangents(Input=XMLPolyDataReader(FileName=[sys.argv[1]])))
normals = lines.GetPointData().GetNormals()
print("array %s" % normals.GetName())
for i in range(lines.GetNumberOfPoints()):
    print("tangent %.9g %.9g %.9g" % normals.GetTuple3(i))
