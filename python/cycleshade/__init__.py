"""cycleshade: cycle shading and hatched cycle shading (Weiskopf & Hauser, GI 2005).

Keyword names are the command line's flags: ``--hspacing`` is ``hspacing=``, ``--aa off``
is ``aa=False``, ``--eye 1,2,3`` is ``eye=(1, 2, 3)``, ``--size 800x600`` is
``size=(800, 600)``. ``cycleshade render --help`` lists them with their units; docs/python.md
is the guide.

    import cycleshade as cs
    frame = cs.render(scene="torus", preset="fig8b", size=(640, 480))
    frame.save("torus.png")              # frame.image is (H, W, 3) uint8, as the PNG
"""
import copy as _copy
import json as _json

from . import _cycleshade
from ._cycleshade import (Field, FileError, Frame, Line, Scene, backend_names, builtin_field_names,
                          builtin_names, preset_names)

__all__ = ["render", "Renderer", "Frame", "Scene", "load", "builtin", "mesh", "volume", "curves",
           "preset", "Shading", "shade", "field", "grid_field", "streamlines", "pathlines", "face_shapes",
           "streaklines", "continuity", "Field", "Line", "FileError", "preset_names", "builtin_names",
           "builtin_field_names", "backend_names"]


class Renderer:
    """A renderer of one backend ("cpu", "gl", or "auto": gl where OpenGL 4.5 can be had,
    else cpu). It keeps its context, and the Scene it last drew uploaded, between calls:
    a turntable of one Scene uploads it once."""

    def __init__(self, backend="auto"):
        self._r = _cycleshade.Renderer(backend)

    backend = property(lambda self: self._r.backend, doc="The backend that renders: cpu or gl")
    device = property(lambda self: self._r.device, doc="What renders: embree, or the GL renderer's name")
    note = property(lambda self: self._r.note, doc="Why auto chose cpu, where it did")
    scene_uploads = property(lambda self: self._r.scene_uploads,
                             doc="How often scene geometry went to the GPU (gl)")

    def render(self, model=None, **options):
        """Renders `model` (a file path, a Scene, or None for scene=NAME, default the blend
        scene) and returns a Frame. Options are the command line's (cycleshade render
        --help), plus aovs=["s_c", ...], shading=Shading and progress=callable(what, fraction).
        The GIL is released while it works; Ctrl-C cancels it (KeyboardInterrupt)."""
        return self._r._render(model, options)


_renderers = {}


def render(model=None, *, backend="auto", **options):
    """Renders as Renderer(backend).render does, with one Renderer kept per backend."""
    if backend not in _renderers:
        _renderers[backend] = Renderer(backend)
    return _renderers[backend].render(model, **options)


def load(path, *, progress=None, **options):
    """A model file as a Scene: a mesh (OBJ, STL, PLY, glTF, ...), a CAD part (STEP, IGES,
    BREP: deflection=, angular_deflection=, edges="continuity"), a VTK surface or a
    volume (its isosurface at iso=, or volume_mode="dvr"). Also field="abc" and the flow
    keywords for lines over it. Raises FileError (an OSError) naming the file."""
    return _cycleshade._load(str(path), options, progress)


def builtin(name, **options):
    """A built-in scene as a Scene: one of builtin_names()."""
    return _cycleshade._builtin(name, options)


def mesh(vertices, triangles, normals=None, *, crease=40.0):
    """A triangle mesh from arrays: vertices (N, 3), triangles (M, 3) of vertex indices
    (counter-clockwise seen from outside), normals (N, 3) or None (then smooth normals with
    creases sharper than `crease` degrees, as a mesh file without normals gets)."""
    return _cycleshade._mesh(vertices, triangles, normals, crease)


def volume(array, *, spacing=(1, 1, 1), origin=(0, 0, 0), name="volume", **options):
    """A scalar volume from an (nx, ny, nz) array, sample [i, j, k] at origin + (i, j, k) *
    spacing: its isosurface (iso=, default the middle of its range) or, with
    volume_mode="dvr" or "mip", the volume itself (tf=, tf_window=, ...)."""
    return _cycleshade._volume(array, spacing, origin, name, options)


def curves(lines):
    """Curves to draw with the shading of curves (Eq. 7): a list of (n, 3) arrays or of the
    Lines that streamlines() returns."""
    return _cycleshade._curves(list(lines))


class _Section:
    """One object of a Shading's JSON, its keys as attributes; setting one validates."""

    def __init__(self, owner, data):
        object.__setattr__(self, "_owner", owner)
        object.__setattr__(self, "_data", data)

    def __getattr__(self, key):
        data = object.__getattribute__(self, "_data")
        if key not in data:
            raise AttributeError(f"no key '{key}' here (keys: {', '.join(sorted(data))})")
        value = data[key]
        return _Section(self._owner, value) if isinstance(value, dict) else value

    def __setattr__(self, key, value):
        data = object.__getattribute__(self, "_data")
        if key not in data:
            raise AttributeError(f"no key '{key}' here (keys: {', '.join(sorted(data))})")
        old = data[key]
        data[key] = value
        try:
            self._owner._validate()
        except ValueError:
            data[key] = old
            raise

    def __dir__(self):
        return sorted(object.__getattribute__(self, "_data"))

    def __repr__(self):
        return repr(object.__getattribute__(self, "_data"))


class Shading(_Section):
    """Shading parameters with the attributes of the JSON preset format (docs/cli.md;
    angles in degrees): p.cycle.mapping.spacing_deg = 6. A value the library refuses raises
    ValueError naming it, and the old value stays."""

    def __init__(self, data):
        super().__init__(self, data)

    @classmethod
    def from_json(cls, text):
        """Parses preset JSON (it may start "from_preset"); ValueError names a bad key."""
        return cls(_json.loads(_cycleshade._normalised_json(text)))

    def to_json(self):
        return _json.dumps(object.__getattribute__(self, "_data"), indent=2)

    def copy(self):
        return Shading(_copy.deepcopy(object.__getattribute__(self, "_data")))

    def _validate(self):
        _cycleshade._normalised_json(self.to_json())

    def __eq__(self, other):
        """The same parameters (6 and 6.0 alike), as the library reads them."""
        return isinstance(other, Shading) and (_cycleshade._normalised_json(self.to_json()) ==
                                               _cycleshade._normalised_json(other.to_json()))


def preset(name):
    """A built-in preset (one of preset_names()) as a Shading."""
    return Shading(_json.loads(_cycleshade._preset_json(name)))


def shade(normals, views, lights, shading=None, ups=None, *, eval="direct"):
    """The shading model at points, vectorised: normals, views (towards the viewer), lights
    (towards the light) and ups (the image's up, default (0, 1, 0)) as (N, 3) arrays or one
    3-vector for all; shading a Shading or preset name (default "default"). Returns
    (colours (N, 3), {"s_c", "s_h", "fade", "alpha", "ndotl", "rdotv": (N,)}). Normals are
    turned to face the viewer, as the renderers do."""
    if shading is None:
        shading = "default"
    if isinstance(shading, str):
        shading = preset(shading)
    return _cycleshade._shade(normals, views, lights, shading.to_json(), ups, eval)


def field(name, **options):
    """A vector field: built in (builtin_field_names()) or a file (.vti, .vtk, .vtu, .nrrd,
    .nhdr, .pvd, or a numbered pattern U_###.vti with time_step=)."""
    return _cycleshade._field(str(name), options)


def grid_field(array, *, spacing=(1, 1, 1), origin=(0, 0, 0), name="grid"):
    """A field on a regular grid from an (nx, ny, nz, 3) array, trilinear between samples."""
    return _cycleshade._grid_field(array, spacing, origin, name)


def streamlines(field, seeds=None, *, progress=None, **options):
    """Streamlines of `field` (a Field or a name for field()) from seeds (K, 3), and/or the
    command line's seeding (rake=, plane=, random=, even=) and integration keywords
    (integrator="rk45", tolerance=, step=, max_length=, max_steps=, direction="both").
    Returns Lines: points (n, 3), times, and why each end stopped."""
    if not isinstance(field, Field):
        field = globals()["field"](field)
    return _cycleshade._trace(field, seeds, options, progress)


def pathlines(field, seeds=None, *, t0=None, t1=None, **options):
    """Pathlines of an unsteady field from t0 to t1 (default the time series' range)."""
    options.update({k: v for k, v in (("t0", t0), ("t1", t1)) if v is not None})
    return streamlines(field, seeds, pathlines=True, **options)


def streaklines(field, seeds=None, *, releases=20, **options):
    """Streaklines: `releases` particles released at each seed from t0 to t1, where they
    are at t1."""
    return streamlines(field, seeds, streaklines=releases, **options)


def continuity(path, **options):
    """The edges of a CAD part by continuity class (G0, G1, G2, boundary, seam,
    non-manifold) as records, with g1_angle=, g2_curvature=, samples= as for
    `cycleshade continuity`: its JSON's edges (faces, class, length, midpoint, ends,
    curve, surfaces, ...) with tuples for lists."""
    return _cycleshade._continuity(str(path), options)


def face_shapes(path, **options):
    """Every face of a CAD part as a record (`cycleshade continuity --faces`): its surface
    type, area, largest k1, smallest k2 and smallest radius from the B-rep (1/model units,
    inf and NaN where undefined), its draft range in degrees and the shares of its area per
    draft class against pull= (default (0, 0, 1)) and draft_angle= (degrees, default 3)."""
    return _cycleshade._face_shapes(str(path), options)
