"""Bad input raises ValueError (parameters), FileError, an OSError (files), or TypeError (an
unknown keyword), with the command line's one-line messages; the interpreter never dies."""
import numpy as np
import pytest

import cycleshade as cs


def test_files_raise_oserror_naming_the_file(out):
    with pytest.raises(OSError, match="missing.obj: no such file"):
        cs.load(out / "missing.obj")
    (out / "cut.stl").write_bytes(b"solid cut\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0")
    with pytest.raises(cs.FileError, match="cut.stl"):
        cs.load(out / "cut.stl")
    (out / "step.brep").write_text("ISO-10303-21;\n")
    with pytest.raises(cs.FileError, match="not a BREP file: its content is STEP"):
        cs.render(out / "step.brep")
    with pytest.raises(OSError, match="no such file"):
        cs.continuity(out / "none.step")


@pytest.mark.parametrize("options, message", [
    (dict(spacing=-3), "cycle spacing must be between"),
    (dict(spacing=float("nan")), "cycle spacing"),
    (dict(size=(0, 10)), "--size"),
    (dict(size=(90000, 90000)), "over the budget"),
    (dict(light=(0, 0, 0)), "light direction is the zero vector"),
    (dict(eye=(1, 2)), "eye=: expected 3 numbers"),
    (dict(eye="a,b,c"), "--eye: expected x,y,z"),
    (dict(fov=30, ortho=2), "exclude each other"),
    (dict(scene="teapot"), "unknown scene 'teapot'"),
    (dict(preset="fig9z"), "unknown preset 'fig9z'"),
    (dict(aa="maybe"), "--aa: expected on or off"),
    (dict(spp=1.5), "spp=: expected a whole number"),
    (dict(silhouettes="yes"), "silhouettes=: expected True or False"),
    (dict(aovs=["colour"]), "unknown channel 'colour'"),
    (dict(aovs="s_c"), "a list of names"),
])
def test_parameters_raise_valueerror_with_the_clis_message(options, message):
    with pytest.raises(ValueError, match=message):
        cs.render(size=options.pop("size", (16, 16)), backend="cpu", **options)


def test_an_unknown_keyword_is_a_typeerror():
    with pytest.raises(TypeError, match="unexpected keyword argument 'frobnicate'"):
        cs.render(frobnicate=1)
    with pytest.raises(TypeError, match="'--spacing'"):
        cs.render(**{"--spacing": 3})


def test_arrays_of_the_wrong_shape_or_content():
    with pytest.raises(ValueError, match=r"vertices: expected an \(N, 3\) array"):
        cs.mesh(np.zeros((4, 2)), [[0, 1, 2]])
    with pytest.raises(ValueError, match="triangle 0 names vertex 7, there are 3"):
        cs.mesh(np.eye(3), [[0, 1, 7]])
    with pytest.raises(ValueError, match="no triangles"):
        cs.mesh(np.eye(3), np.zeros((0, 3), dtype=int))
    with pytest.raises(ValueError, match="non-finite|not finite"):
        cs.mesh(np.array([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]]), [[0, 1, 2]])
    with pytest.raises(ValueError, match="volume: a sample is not finite"):
        cs.volume(np.full((3, 3, 3), np.inf))
    with pytest.raises(ValueError, match="no surface"):
        cs.volume(np.zeros((3, 3, 3)), iso=0.5)  # a zero field has no isosurface
    with pytest.raises(ValueError, match="grid_field: expected an"):
        cs.grid_field(np.zeros((3, 3, 3)))
    with pytest.raises(ValueError, match="seeds: expected a"):
        cs.streamlines("abc", np.zeros(3))
    with pytest.raises(ValueError, match="curves: no curve"):
        cs.curves([np.zeros((1, 3))])


def test_a_zero_field_says_why_it_has_no_lines():
    zero = cs.grid_field(np.zeros((3, 3, 3, 3)))
    with pytest.warns(UserWarning, match="ended at their seed: stagnation"):
        lines = cs.streamlines(zero, [[1, 1, 1]])
    assert len(lines) == 1 and len(lines[0]) == 1
