"""CAD parts from Python: the continuity table as records equals `cycleshade continuity
--json`; a part with exact normals renders as the command line renders it."""
import json

import numpy as np
import pytest

import cycleshade as cs
from conftest import cycleshade

BOTTLE = "/usr/share/opencascade/data/occ/bottle.brep"


def test_the_continuity_table_equals_the_clis():
    cli = json.loads(cycleshade("continuity", BOTTLE, "--json", "--g1-angle", "2"))
    rows = cs.continuity(BOTTLE, g1_angle=2)
    assert len(rows) == len(cli["edges"]) == 141
    for row, e in zip(rows, cli["edges"]):
        assert row["edge"] == e["edge"] and row["class"] == e["class"]
        assert list(row["faces"]) == e["faces"]
        assert row["max_angle_deg"] == e["max_angle_deg"]
        assert list(row["midpoint"]) == e["midpoint"] and [list(p) for p in row["ends"]] == e["ends"]
        assert row["curve"] == e["curve"] and list(row["surfaces"]) == e["surfaces"]
        assert len(row["surfaces"]) == len(row["faces"])
    assert {r["class"] for r in rows} <= {"G0", "G1", "G2", "boundary", "seam", "non-manifold"}
    # A seam is a face meeting itself: the same face on both sides.
    seams = [r for r in rows if r["class"] == "seam"]
    assert seams and all(len(r["faces"]) == 2 and r["faces"][0] == r["faces"][1] for r in seams)


def test_a_part_with_exact_normals_renders_as_the_cli(out):
    cycleshade("render", BOTTLE, "--exact-normals", "--deflection", "2", "--size", "64x64", "--backend", "cpu",
               "-o", out / "cli.png")
    part = cs.load(BOTTLE, deflection=2)
    frame = cs.render(part, exact_normals=True, size=(64, 64), backend="cpu")
    frame.save(out / "py.png")
    assert (out / "py.png").read_bytes() == (out / "cli.png").read_bytes()
    # Said to load(), exact normals stay with the Scene.
    loaded_so = cs.load(BOTTLE, deflection=2, exact_normals=True)
    cs.render(loaded_so, size=(64, 64), backend="cpu").save(out / "loaded.png")
    assert (out / "loaded.png").read_bytes() == (out / "cli.png").read_bytes()
    coarse = cs.render(cs.load(BOTTLE, deflection=2), size=(64, 64), backend="cpu")
    assert not np.array_equal(coarse.image, frame.image), "exact normals change the coarse part's picture"


def test_a_scene_and_a_scene_keyword_exclude_each_other():
    with pytest.raises(ValueError, match="scene= is not an option of render.*give it to load"):
        cs.render(cs.builtin("sphere"), scene="torus")
    with pytest.raises(ValueError, match="edges= .*give it to load"):
        cs.render(cs.load(BOTTLE, deflection=2), edges="continuity")
    with pytest.raises(ValueError, match="preset= is not an option of continuity"):
        cs.continuity(BOTTLE, preset="kinks")


def test_face_shapes_equal_the_clis():
    crank = "/usr/share/opencascade/data/occ/CrankArm.brep"
    cli = json.loads(cycleshade("continuity", crank, "--json", "--faces", "--pull", "0,1,0", "--draft-angle", "2"))
    rows = cs.face_shapes(crank, pull=(0, 1, 0), draft_angle=2)
    assert len(rows) == len(cli["face_shapes"]) > 10
    for row, want in zip(rows, cli["face_shapes"]):
        assert row["face"] == want["face"] and row["surface"] == want["surface"]
        assert row["area"] == pytest.approx(want["area"], rel=1e-12)
        assert row["draft_share"] == pytest.approx(want["draft_share"], abs=1e-12)
        for key in ("k1_max", "k2_min", "min_radius", "draft_min_deg", "draft_max_deg"):
            if want[key] is None:  # JSON's null: infinite or undefined
                assert not np.isfinite(row[key])
            else:
                assert row[key] == pytest.approx(want[key], rel=1e-12, abs=1e-15)
    with pytest.raises(ValueError, match="--pull"):
        cs.face_shapes(crank, pull=(0, 0, 0))

