"""Shared by the module's tests: where to write, the cycleshade program, and a PNG reader
of our own (zlib and the PNG filters, nothing of cycleshade's), to compare images."""
import os
import pathlib
import struct
import subprocess
import zlib

import numpy as np
import pytest

import cycleshade as cs


@pytest.fixture
def out(request):
    """A fresh folder for this test's files."""
    base = pathlib.Path(os.environ.get("CS_TEST_OUTPUT_DIR", "/tmp/cycleshade-pytest"))
    folder = base / request.node.name
    if folder.exists():
        for f in folder.iterdir():
            f.unlink()
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def cycleshade(*args):
    """Runs the cycleshade program; returns its stdout, failing the test on an error."""
    exe = os.environ.get("CS_CYCLESHADE_EXE", "build/apps/cycleshade/cycleshade")
    r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def read_png(path):
    """An 8-bit RGB, non-interlaced PNG as an (H, W, 3) uint8 array."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert (depth, colour, interlace) == (8, 2, 0), "only 8-bit RGB, not interlaced"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 3
    rows = np.zeros((height, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=y * (stride + 1) + 1).astype(np.int32)
        cur = np.zeros(stride, dtype=np.int32)
        for x in range(stride):
            a = cur[x - 3] if x >= 3 else 0
            b = prev[x]
            c = prev[x - 3] if x >= 3 else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + p) & 0xFF
        rows[y] = cur
        prev = cur
    return rows.reshape(height, width, 3).astype(np.uint8)


def gl_or_skip():
    """The gl backend; in CI (CI=true) its absence fails instead of skipping."""
    try:
        return cs.Renderer("gl")
    except RuntimeError as e:
        if os.environ.get("CI") == "true":
            pytest.fail(f"no OpenGL 4.5 in CI: {e}")
        pytest.skip(f"no OpenGL 4.5 here: {e}")
