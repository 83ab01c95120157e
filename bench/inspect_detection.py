"""How often a shading shows a small flaw: the user study's sphere with a line or triangle
imperfection whose normal is tilted by --tilt degrees (0.25 by default), placed at random
(--placements seeds per type, the study's own random placement), in one fixed 300x300 view.
A flaw counts as shown where its image differs visibly from the flawless sphere's: at least
15 pixels by at least 3/255 in some channel. docs/analysis.md quotes a run:

    scripts/python bench/inspect_detection.py --json docs/bench/inspect-detection.json
"""
import argparse
import datetime
import json
import platform
import subprocess

import numpy as np

import cycleshade as cs

VIEW = dict(eye=(0, 0, 3.2), target=(0, 0, 0), up=(0, 1, 0), size=(300, 300), fov=40)


def shown(image, flawless):
    differs = np.abs(image.astype(int) - flawless.astype(int)).max(axis=2) >= 3
    return int(differs.sum()) >= 15


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--presets", default="fig8c,inspect")
    parser.add_argument("--placements", type=int, default=200)
    parser.add_argument("--tilt", type=float, default=0.25)
    parser.add_argument("--json", help="also write the figures as a JSON record")
    args = parser.parse_args()
    renderer = cs.Renderer("cpu")
    records = []
    for preset in args.presets.split(","):
        flawless = renderer.render(scene="sphere", preset=preset, **VIEW).image
        for kind in ("line", "triangle"):
            hits = 0
            for seed in range(args.placements):
                frame = renderer.render(scene="study", preset=preset, study_type=kind, seed=seed,
                                        study_tilt=args.tilt, **VIEW)
                hits += shown(frame.image, flawless)
            share = hits / args.placements
            records.append({"preset": preset, "imperfection": kind, "tilt_deg": args.tilt,
                            "placements": args.placements, "shown": hits, "share": share})
            print(f"{preset:12s} {kind:9s} {hits:4d} of {args.placements} shown ({100 * share:.1f}%)", flush=True)
    if args.json:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
        with open(args.json, "w") as f:
            json.dump({"date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                       "commit": commit, "machine": platform.processor() or platform.machine(),
                       "view": {k: v for k, v in VIEW.items()}, "results": records}, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
