# What the ParaView scripts share (scripts/paraview-*.py, tests/paraview/*.py): a render
# view like cycleshade's, a source shown with one of our shader-replacement presets or the
# Cycle Shading plugin's representation, the camera, the screenshot.
from paraview.simple import *  # noqa: F401,F403
import paraview.simple as pv


def make_view(width, height):
    """A render view of cycleshade's background, without axes or FXAA."""
    # In the Qt client, the view it shows (it draws no other); else a new one.
    view = pv.GetActiveView() or pv.CreateView('RenderView')
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0
    view.Background = [0.16, 0.17, 0.2]
    try:  # ParaView 5.10+: the background comes from the palette unless told otherwise
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def is_plugin(spec):
    """A shading spec is a preset file (FILE.json, for Shader Replacements) or
    'plugin:PRESET[,Property=VALUE...]': the Cycle Shading plugin's representation with
    that preset and properties (VALUE: a number, or numbers joined by ':')."""
    return spec.startswith('plugin:')


def show_shaded(source, view, spec, line_width=1.0, solid=True):
    """Shows `source` in `view` shaded by `spec`; `solid`: in white, so that the preset's
    own colours show (else the caller colours it)."""
    display = pv.Show(source, view)
    display.Interpolation = 'Gouraud'  # point normals, interpolated per pixel
    if solid:
        display.ColorArrayName = ['POINTS', '']
    display.DiffuseColor = [1.0, 1.0, 1.0]
    display.AmbientColor = [1.0, 1.0, 1.0]
    display.LineWidth = line_width
    if is_plugin(spec):
        fields = spec[len('plugin:'):].split(',')
        display.SetRepresentationType('Cycle Shading')
        display.CycleShadingPreset = fields[0]
        for field in fields[1:]:
            name, value = field.split('=')
            numbers = [float(x) if '.' in x else int(x) for x in value.split(':')]
            setattr(display, name, numbers if len(numbers) > 1 else numbers[0])
    else:
        display.UseShaderReplacements = 1
        with open(spec) as f:
            display.ShaderReplacements = f.read()
    return display


def with_tangents(lines, spec, tangent_expression):
    """Lines whose point normals are their unit tangents, as both ways of shading lines
    take them: the plugin's Line Tangents filter, or for a preset file a Calculator of
    `tangent_expression` (Float32: VTK's shaders take no other)."""
    if is_plugin(spec):
        return pv.LineTangents(Input=lines)
    tangents = pv.Calculator(Input=lines)
    tangents.Function = tangent_expression
    tangents.ResultArrayName = 'tangent_normals'
    tangents.ResultNormals = 1
    tangents.ResultArrayType = 'Float'
    return tangents


def set_camera(view, eye, target, up, fov):
    """After a first render (which resets the camera to the data). fov: the vertical angle
    in degrees, or 'parallel:S' for a parallel projection S units from the centre to the top."""
    pv.Render(view)
    view.CameraPosition, view.CameraFocalPoint, view.CameraViewUp = list(eye), list(target), list(up)
    fov = str(fov)
    if fov.startswith('parallel:'):
        view.CameraParallelProjection = 1
        view.CameraParallelScale = float(fov[len('parallel:'):])
    else:
        view.CameraParallelProjection = 0
        view.CameraViewAngle = float(fov)
    pv.Render(view)


def save(view, out, width, height):
    pv.SaveScreenshot(out, view, ImageResolution=[width, height], TransparentBackground=0)
    print("rendered " + out)


def vec3(text):
    return [float(x) for x in text.split(',')]
