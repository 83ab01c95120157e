"""cs.shade against the spec's equations written out again in numpy (shading_model.md:
Eq. 2-3, the Lambert modulation, Phong's diffuse term, Eq. 5 by cross products), sharing
nothing with the library but the parameters' JSON."""
import json

import numpy as np
import pytest

import cycleshade as cs

rng = np.random.default_rng(7)


def unit(a):
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def g(mapping, alpha):
    """Eq. 3 with every maximum summed (no support window); its colour channels as well."""
    spacing, width = np.radians(mapping["spacing_deg"]), np.radians(mapping["width_deg"])
    imax = mapping["imax"] if mapping["imax"] is not None else int(np.floor(np.pi / spacing + 1e-9))
    weights = mapping["weights"] or [1.0]
    colours = mapping["colours"] or [[1.0, 1.0, 1.0]]
    gap = np.array(mapping["gap"])
    assert mapping["profile"] == "gauss"
    s = np.zeros_like(alpha)
    rgb = np.tile(gap, (len(alpha), 1))
    for i in range(imax + 1):
        p = weights[i % len(weights)] * np.exp(-0.5 * ((alpha - i * spacing) / width) ** 2)
        s += p
        rgb += p[:, None] * (np.array(colours[i % len(colours)]) - gap)
    return s, rgb


def points(n):
    normals = unit(rng.normal(size=(n, 3)))
    views = unit(rng.normal(size=(n, 3)))
    normals *= np.sign(np.sum(normals * views, axis=1))[:, None]  # facing the viewer
    lights = unit(rng.normal(size=(n, 3)))
    ups = unit(rng.normal(size=(n, 3)))
    return normals, views, lights, ups


# The library cuts its Gaussians at 7.43 widths, where they are below 1e-12.
TOLERANCE = 1e-9


@pytest.mark.parametrize("name", ["default", "fig8b", "fig8c"])
def test_cycle_shading_equals_the_spec(name):
    p = cs.preset(name)
    q = json.loads(p.to_json())
    n, v, l, u = points(2000)
    colours, terms = cs.shade(n, v, l, p, ups=u)
    n_dot_l = np.sum(n * l, axis=1)
    r = 2 * n_dot_l[:, None] * n - l                            # the mirror reflection (Eq. 6, k = 2)
    r_dot_v = np.clip(np.sum(r * v, axis=1), -1, 1)
    alpha = np.arccos(r_dot_v)                                  # Eq. 2
    s_c, pattern = g(q["cycle"]["mapping"], alpha)              # Eq. 3
    ph = q["phong"]
    base = (ph["ka"] + ph["kd"] * np.maximum(0, n_dot_l))[:, None] * np.array(ph["colour"])
    wt = q["cycle"]["lambert_weight"]
    lambert = wt * np.maximum(0, n_dot_l) + (1 - wt)            # s_c' = w(max(0, L.N)) s_c
    expected = np.clip(base + q["cycle"]["strength"] * lambert[:, None] * pattern, 0, 1)
    assert q["base"] == "phong" and not q["highlights"] and q["pattern"] == "cycle"
    np.testing.assert_allclose(terms["alpha"], alpha, atol=1e-12)
    np.testing.assert_allclose(terms["rdotv"], r_dot_v, atol=1e-12)
    np.testing.assert_allclose(terms["s_c"], s_c, atol=TOLERANCE)
    np.testing.assert_allclose(terms["ndotl"], n_dot_l, atol=1e-12)
    np.testing.assert_allclose(colours, expected, atol=TOLERANCE)


def test_the_hatching_argument_is_eq5():
    p = cs.preset("hatched")
    q = json.loads(p.to_json())
    n, v, l, u = points(2000)
    _, terms = cs.shade(n, v, l, p, ups=u)
    r = 2 * np.sum(n * l, axis=1)[:, None] * n - l
    d = np.sum(unit(np.cross(v, r)) * unit(np.cross(v, u)), axis=1)  # Eq. 5 by its cross products
    s_h, _ = g(q["hatch"]["mapping"], np.arccos(np.clip(d, -1, 1)))
    # Near perfect reflection V x R vanishes and its direction is noise; the hatching is
    # faded out there (fade below 1e-3), so those points are left out.
    keep = terms["fade"] > 1e-3
    assert keep.sum() > 1500
    np.testing.assert_allclose(terms["s_h"][keep], s_h[keep], atol=1e-7)


def test_one_vector_stands_for_all_and_normals_turn_to_the_viewer():
    n, v, l, u = points(10)
    a, _ = cs.shade(n, [0, 0, 1], [0.5, 0.7, 1], "default")
    b, _ = cs.shade(n, np.tile([0, 0, 1], (10, 1)), np.tile([0.5, 0.7, 1], (10, 1)), "default")
    assert np.array_equal(a, b)
    # -N and N shade alike: either is turned to face the viewer.
    c, _ = cs.shade(-n, [0, 0, 1], [0.5, 0.7, 1], "default")
    assert np.array_equal(a, c)


def test_bad_vectors_are_named():
    with pytest.raises(ValueError, match=r"normals\[1\] is zero"):
        cs.shade([[0, 0, 1], [0, 0, 0]], [0, 0, 1], [0, 0, 1])
    with pytest.raises(ValueError, match="views: expected an"):
        cs.shade([[0, 0, 1]], [[0, 0, 1], [0, 1, 0]], [0, 0, 1])
