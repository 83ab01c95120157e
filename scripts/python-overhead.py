#!/usr/bin/env python3
"""The Python module's overhead against the command line's, for the same image.

    scripts/python scripts/python-overhead.py [--json docs/bench/python-overhead-2core.json]

For each case it times, in one run: `cycleshade render ... -v` as a process (its wall time,
and the render time it reports itself), and cs.render(...) with the same options in this
process (a Renderer kept, as cs.render keeps one per backend). Median of 5 after one
untimed call each. The Python call includes loading the scene, as the command does.
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import time

import cycleshade as cs

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.environ.get("CS_CYCLESHADE_EXE", os.path.join(ROOT, "build/apps/cycleshade/cycleshade"))
BOTTLE = "/usr/share/opencascade/data/occ/bottle.brep"
CASES = [
    ("torus 800x600", ["--scene", "torus", "--size", "800x600"], dict(scene="torus", size=(800, 600))),
    ("bottle.brep 800x600", [BOTTLE, "--size", "800x600"], dict(model=BOTTLE, size=(800, 600))),
    ("torus 1600x1200 spp 4", ["--scene", "torus", "--size", "1600x1200", "--spp", "4"],
     dict(scene="torus", size=(1600, 1200), spp=4)),
]
RUNS = 5


def cli(args, backend, out):
    start = time.perf_counter()
    r = subprocess.run([EXE, "render", *args, "--backend", backend, "-v", "-o", out], capture_output=True, text=True,
                       check=True)
    wall = time.perf_counter() - start
    render = float(re.search(r"spp, ([0-9.]+) s", r.stderr).group(1))
    return wall, render


def python(options, backend):
    options = dict(options)
    model = options.pop("model", None)
    start = time.perf_counter()
    cs.render(model, backend=backend, **options)
    return time.perf_counter() - start


def commit():
    """`git describe --always --dirty` of the checkout, or "unknown" (as cycleshade bench records)."""
    try:
        return subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)), "describe", "--always",
                               "--dirty"], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the record here")
    args = parser.parse_args()
    started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    out = "/tmp/cycleshade-overhead.png"
    rows = []
    for backend in ["cpu", "gl"]:
        for name, cli_args, options in CASES:
            cli(cli_args, backend, out), python(options, backend)  # untimed: caches, the context
            c = [cli(cli_args, backend, out) for _ in range(RUNS)]
            p = [python(options, backend) for _ in range(RUNS)]
            row = {"backend": backend, "case": name, "cli_wall_s": statistics.median(w for w, _ in c),
                   "cli_render_s": statistics.median(r for _, r in c), "python_call_s": statistics.median(p)}
            row["python_over_cli_render"] = row["python_call_s"] / row["cli_render_s"]
            row["python_over_cli_wall"] = row["python_call_s"] / row["cli_wall_s"]
            rows.append(row)
            print(f"{backend:4} {name:24} CLI wall {row['cli_wall_s']:.3f} s (render {row['cli_render_s']:.3f} s), "
                  f"Python call {row['python_call_s']:.3f} s = {row['python_over_cli_render']:.2f}x the CLI's render, "
                  f"{row['python_over_cli_wall']:.2f}x its wall time")
    record = {"machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
              "renderers": {b: cs.Renderer(b).device for b in ["cpu", "gl"]}, "runs": RUNS, "rows": rows,
              "commit": commit(), "date": started}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(record, f, indent=2)
        print(args.json)


if __name__ == "__main__":
    main()
