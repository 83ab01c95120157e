"""Fields and their lines from Python: a numpy grid, the built-in fields, the command
line's seeding and integration keywords."""
import numpy as np
import pytest

import cycleshade as cs


def rotation(n=17):
    """u = (-y, x, 0) on [-2, 2]^2 x [-1, 1]: its streamlines are circles about the z axis."""
    x = np.linspace(-2, 2, n)
    z = np.linspace(-1, 1, 5)
    X, Y, Z = np.meshgrid(x, x, z, indexing="ij")
    u = np.stack([-Y, X, np.zeros_like(Z)], axis=-1)
    return cs.grid_field(u, spacing=(x[1] - x[0], x[1] - x[0], z[1] - z[0]), origin=(-2, -2, -1))


def test_streamlines_of_a_numpy_rotation_are_circles():
    field = rotation()
    assert field.domain == ((-2, -2, -1), (2, 2, 1))
    assert field([1, 0, 0]) == pytest.approx((0, 1, 0))
    lines = cs.streamlines(field, [[1, 0, 0], [0, 1.5, 0.5]], max_length=5, tolerance=1e-8)
    assert len(lines) == 2
    for line, radius in zip(lines, [1, 1.5]):
        r = np.hypot(line.points[:, 0], line.points[:, 1])
        # A linear field is exact in trilinear interpolation: only the integrator's error is
        # left, 1e-8 a step; the two end points are cut to max_length on the last step's
        # chord, which lies inside the circle by up to 1 - cos(step / 2).
        np.testing.assert_allclose(r[1:-1], radius, atol=1e-6)
        np.testing.assert_allclose(r[[0, -1]], radius, atol=1e-4)
        assert line.points.shape[1] == 3 and len(line.times) == len(line)
        assert line.forward_end == "max-length" and line.backward_end == "max-length"
        assert np.allclose(line.points[line.seed_index], [[1, 0, 0], [0, 1.5, 0.5]][lines.index(line)])


def test_the_command_lines_seeding_and_integration():
    lines = cs.streamlines("abc", rake="0,0,0:1,1,1:7", integrator="rk4", step=0.01, max_steps=50,
                           direction="forward")
    assert len(lines) == 7
    assert all(l.backward_end == "" and l.forward_end == "max-steps" for l in lines)
    assert all(l.steps == 50 for l in lines)
    assert "tornado" in cs.builtin_field_names()


def test_pathlines_of_a_steady_field_note_that_they_are_streamlines():
    with pytest.warns(UserWarning, match="is steady"):
        lines = cs.pathlines("abc", [[1, 1, 1]], t0=0, t1=2)
    assert lines[0].times[-1] == pytest.approx(2, abs=1e-9)


def test_lines_draw_as_curves():
    lines = cs.streamlines("abc", random=30, seed=3)
    assert [len(l) for l in cs.streamlines("abc", random=30, seed=3)] == [len(l) for l in lines]
    assert [len(l) for l in cs.streamlines("abc", random=30, seed=4)] != [len(l) for l in lines], "seed= draws the seeds"
    scene = cs.curves(lines)
    assert scene.curves == sum(len(l) > 1 for l in lines)
    as_float32 = cs.curves([l.points.astype(np.float32) for l in lines])  # converted, not viewed
    assert np.allclose(as_float32.bounds, scene.bounds, atol=1e-5)
    frame = cs.render(scene, size=(48, 36), backend="cpu")
    assert frame.image.std() > 5


def test_a_field_file_renders_as_the_cli_does(out):
    from conftest import cycleshade
    cycleshade("render", "--field", "abc", "--random", "40", "--size", "64x48", "--backend", "cpu", "-o", out / "cli.png")
    frame = cs.render(field="abc", random=40, size=(64, 48), backend="cpu")
    frame.save(out / "py.png")
    assert (out / "py.png").read_bytes() == (out / "cli.png").read_bytes()
