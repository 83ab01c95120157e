"""cs.render against `cycleshade render`: the same options give the same image, byte for
byte, on both backends; keywords are the command line's flags; frames show in Jupyter."""
import numpy as np
import pytest

import cycleshade as cs
from conftest import cycleshade, gl_or_skip, read_png


def same_as_cli(out, cli_args, backend, model=None, **options):
    cli_png, py_png = out / "cli.png", out / "python.png"
    cycleshade("render", *cli_args, "--backend", backend, "-o", cli_png)
    frame = cs.render(model, backend=backend, **options)
    frame.save(py_png)
    assert py_png.read_bytes() == cli_png.read_bytes()
    assert np.array_equal(frame.image, read_png(cli_png))
    return frame


@pytest.mark.parametrize("backend", ["cpu", "gl"])
def test_the_image_equals_the_clis_byte_for_byte(out, backend):
    if backend == "gl":
        gl_or_skip()
    frame = same_as_cli(out, ["--scene", "torus", "--preset", "fig8b", "--size", "96x64"], backend,
                        scene="torus", preset="fig8b", size=(96, 64))
    assert frame.image.shape == (64, 96, 3) and frame.image.dtype == np.uint8
    assert frame.rgb.shape == (64, 96, 3) and frame.rgb.dtype == np.float32
    assert frame.image.std() > 10, "a picture, not a flat colour"


def test_a_transparent_background_and_views_as_the_cli_makes_them(out):
    cli_png, py_png = out / "cli.png", out / "python.png"
    cycleshade("render", "--scene", "sphere", "--size", "40x30", "--spp", "4", "--background", "transparent",
               "--view", "top", "--zoom", "1.5", "--backend", "cpu", "-o", cli_png)
    frame = cs.render(scene="sphere", size=(40, 30), spp=4, background="transparent", view="top", zoom=1.5,
                      backend="cpu")
    frame.save(py_png)
    assert py_png.read_bytes() == cli_png.read_bytes()  # an RGBA PNG, the same bytes
    assert frame.alpha.shape == (30, 40) and frame.alpha.dtype == np.float32
    assert frame.alpha[0, 0] == 0 and frame.alpha[15, 20] == 1
    assert cs.render(scene="sphere", size=(8, 6), backend="cpu").alpha is None


def test_keywords_are_the_command_lines_flags(out):
    cli = ["--scene", "sphere", "--size", "80x60", "--aa", "off", "--hspacing", "12", "--mode", "hatched",
           "--eye", "0.5,-3,1", "--target", "0,0,0.1", "--light", "1,1,0.5", "--spacing", "7.5", "--silhouettes"]
    same_as_cli(out, cli, "cpu", scene="sphere", size=(80, 60), aa=False, hspacing=12, mode="hatched",
                eye=(0.5, -3, 1), target=np.array([0, 0, 0.1]), light="1,1,0.5", spacing=7.5, silhouettes=True)


def test_a_model_file_and_a_shading_object(out):
    bottle = "/usr/share/opencascade/data/occ/bottle.brep"
    p = cs.preset("kinks")
    p.cycle.mapping.spacing_deg = 6
    (out / "kinks6.json").write_text(p.to_json())
    same_as_cli(out, [bottle, "--size", "64x64", "--preset", out / "kinks6.json", "--edges", "continuity"], "cpu",
                bottle, size=(64, 64), shading=p, edges="continuity")


def test_aovs_by_name_equal_the_clis_npy(out):
    cycleshade("render", "--scene", "torus", "--size", "48x32", "--aov", "s_c,alpha", "--aov-out", out / "a.npy",
               "--backend", "cpu", "-o", out / "a.png")
    cli = np.load(out / "a.npy")
    frame = cs.render(scene="torus", size=(48, 32), aovs=["s_c", "alpha"], backend="cpu")
    assert sorted(frame.aovs) == ["alpha", "s_c"]
    assert np.array_equal(frame.aov("s_c"), cli[:, :, 0])
    assert np.array_equal(frame.aovs["alpha"], cli[:, :, 1])
    with pytest.raises(KeyError, match="no AOV 'depth'"):
        frame.aov("depth")


def test_a_frame_shows_inline_as_its_png(out):
    frame = cs.render(scene="sphere", size=(40, 30), backend="cpu")
    (out / "inline.png").write_bytes(frame._repr_png_())
    assert np.array_equal(read_png(out / "inline.png"), frame.image)
    assert "40x30" in repr(frame)


def torus_mesh(n=24, m=12):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, n, endpoint=False), np.linspace(0, 2 * np.pi, m, endpoint=False),
                       indexing="ij")
    x = (1 + 0.4 * np.cos(v)) * np.cos(u)
    y = (1 + 0.4 * np.cos(v)) * np.sin(u)
    z = 0.4 * np.sin(v)
    vertices = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    triangles = []
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            triangles += [(a, b, c), (a, c, d)]
    return vertices, np.array(triangles)


def test_a_numpy_mesh_renders_as_the_same_mesh_read_from_a_file(out):
    vertices, triangles = torus_mesh()
    with open(out / "torus.obj", "w") as f:
        for p in vertices:
            f.write("v %r %r %r\n" % tuple(float(c) for c in p.astype(np.float32)))
        for t in triangles:
            f.write("f %d %d %d\n" % tuple(t + 1))
    view = dict(size=(80, 60), eye=(2, -2.5, 2), target=(0, 0, 0), up=(0, 0, 1), backend="cpu")
    from_file = cs.render(cs.load(out / "torus.obj"), **view)
    from_numpy = cs.render(cs.mesh(vertices, triangles), **view)
    assert np.array_equal(from_numpy.image, from_file.image)
    assert cs.mesh(vertices, triangles).triangles == len(triangles)


def test_a_renderer_uploads_a_scene_once_for_a_turntable():
    r = gl_or_skip()
    vertices, triangles = torus_mesh()
    torus = cs.mesh(vertices * [1.5, 1, 1], triangles)  # stretched: a turn about z changes the view
    frames = [r.render(torus, size=(32, 24), eye=(3 * np.cos(a), 3 * np.sin(a), 1), target=(0, 0, 0), up=(0, 0, 1))
              for a in np.linspace(0, 2 * np.pi, 36, endpoint=False)]
    assert r.scene_uploads == 1
    assert not np.array_equal(frames[0].image, frames[9].image), "the view turned"
    r.render(cs.mesh(vertices * 2, triangles), size=(32, 24))
    assert r.scene_uploads == 2


def test_scenes_combine():
    vertices, triangles = torus_mesh()
    torus = cs.mesh(vertices + [4, 0, 0], triangles)  # beside the unit sphere, not around it
    both = torus + cs.builtin("sphere")
    assert both.triangles == len(triangles) and both.surfaces == 1
    lo, hi = both.bounds
    assert lo[0] == pytest.approx(-1) and hi[0] == pytest.approx(5.4)
    view = dict(size=(64, 32), eye=(2, -9, 0), target=(2, 0, 0), up=(0, 0, 1), backend="cpu")
    image = cs.render(both, **view).image
    left, right = image[:, :32].std(), image[:, 32:].std()
    assert left > 5 and right > 5, "the sphere on the left, the torus on the right"
    assert np.array_equal(cs.render(torus, **view).image[:, 40:], image[:, 40:])


def test_a_numpy_volume_says_where_its_isosurface_is():
    x = np.linspace(-1, 1, 17)
    X, Y, Z = np.meshgrid(x, x, x, indexing="ij")
    with pytest.warns(UserWarning, match="isosurface at 1.5, the middle of its range 0 to 3"):
        ball = cs.volume(X ** 2 + Y ** 2 + Z ** 2, spacing=(0.125, 0.125, 0.125), origin=(-1, -1, -1))
    assert ball.surfaces == 1
    lo, hi = ball.bounds
    assert lo == pytest.approx((-1, -1, -1)) and hi == pytest.approx((1, 1, 1))
    assert cs.render(ball, size=(32, 32), backend="cpu").image.std() > 5


@pytest.mark.parametrize("backend", ["cpu", "gl"])
def test_curvature_and_draft_maps_with_their_legend(out, backend):
    if backend == "gl":
        gl_or_skip()
    cli = ["--scene", "torus", "--size", "240x180", "--mode", "curvature", "--curvature", "k2", "--legend"]
    frame = same_as_cli(out, cli, backend, scene="torus", size=(240, 180), mode="curvature", curvature="k2",
                        legend=True)
    lo, hi = frame.analysis_range
    assert lo == -hi and hi > 0, "signed: symmetric about 0"
    # The range is the percentiles of what the image shows (k2 on the torus: cos(v) / (1 + 0.4 cos(v))).
    k2 = cs.render(scene="torus", size=(240, 180), backend=backend, aovs=["k2", "mask"])
    values = k2.aov("k2")[k2.aov("mask") > 0]
    assert hi == pytest.approx(max(abs(np.percentile(values, 2)), abs(np.percentile(values, 98))), rel=1e-3)
    draft = cs.render(scene="torus", size=(240, 180), backend=backend, mode="draft", pull=(0, 0, 1),
                      aovs=["draft", "nz", "mask"])
    assert draft.analysis_range is None
    # The torus is seen from outside: the normal channel (towards the viewer) is the outward
    # normal, and the draft's sine its z against the pull (0, 0, 1).
    on = draft.aov("mask") > 0
    assert np.allclose(np.sin(np.radians(draft.aov("draft")[on])), draft.aov("nz")[on], atol=1e-4)
    with pytest.raises(ValueError, match="--curvature: unknown quantity"):
        cs.render(scene="torus", size=(32, 24), mode="curvature", curvature="total")
