"""cycleshade from Python, cell by cell as in a notebook (each "# %%" is a cell; Jupyter and
VS Code run them so). Run it whole with

    scripts/python examples/notebook.py [OUTPUT_FOLDER]

It loads a STEP part from Debian's occt-misc, renders a turntable of it, plots the stripes'
AOV with matplotlib, and traces streamlines of a vector field made in numpy. The test suite
runs it (python/example), so it stays true.
"""
# %% Setup
import pathlib
import sys

import matplotlib
matplotlib.use("Agg")  # files, no window; drop this line in a notebook
import matplotlib.pyplot as plt
import numpy as np

import cycleshade as cs

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "notebook-output")
out.mkdir(parents=True, exist_ok=True)

# %% A CAD part, tessellated once; every pixel shaded with its exact normal on the cpu backend
part = cs.load("/usr/share/opencascade/data/step/screw.step", deflection=0.05)
print(part)  # in a notebook, `cs.render(part)` alone shows the image inline
cs.render(part, size=(480, 360), preset="kinks", exact_normals=True, backend="cpu").save(out / "screw.png")

# %% A turntable: one Renderer keeps the part uploaded (gl) between the frames
renderer = cs.Renderer("auto")
(lo, hi) = np.array(part.bounds)
centre, radius = (lo + hi) / 2, np.linalg.norm(hi - lo)
frames = []
for angle in np.linspace(0, 2 * np.pi, 12, endpoint=False):
    eye = centre + 1.6 * radius * np.array([np.cos(angle), np.sin(angle), 0.5])
    frames.append(renderer.render(part, size=(160, 120), eye=eye, target=centre, up=(0, 0, 1), preset="kinks"))
sheet = np.concatenate([np.concatenate([f.image for f in frames[r * 4:(r + 1) * 4]], axis=1) for r in range(3)])
plt.imsave(out / "turntable.png", sheet)
print(f"{len(frames)} frames on {renderer.backend} ({renderer.device}), the part uploaded {renderer.scene_uploads} time(s)")

# %% The stripes' AOV: s_c, the raw sum of the cycle maxima (Eq. 3), and alpha = arccos(R.V)
frame = cs.render(part, size=(480, 360), preset="kinks", aovs=["s_c", "alpha"], backend="cpu")
fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
for ax, name in zip(axes, ["s_c", "alpha"]):
    shown = ax.imshow(frame.aov(name), cmap="magma")
    ax.set_title(name)
    ax.axis("off")
    fig.colorbar(shown, ax=ax, shrink=0.8)
fig.savefig(out / "aovs.png", dpi=80, bbox_inches="tight")

# %% Streamlines of a field made in numpy: a vortex about z with an upward drift
x = np.linspace(-1, 1, 21)
X, Y, Z = np.meshgrid(x, x, x, indexing="ij")
u = np.stack([-Y, X, 0.2 * np.ones_like(Z)], axis=-1)
field = cs.grid_field(u, spacing=(0.1, 0.1, 0.1), origin=(-1, -1, -1), name="vortex")
seeds = np.column_stack([np.linspace(0.1, 0.9, 12), np.zeros(12), np.full(12, -0.9)])
lines = cs.streamlines(field, seeds, max_length=8)
print(f"{len(lines)} lines; the first ended {lines[0].forward_end} forward after {lines[0].length:.2f} units")
cs.render(cs.curves(lines), size=(480, 360), preset="kinks", curve_width=3, backend="cpu").save(out / "vortex.png")

# %% Shading one's own points: the model alone, vectorised
normals = np.column_stack([np.cos(np.linspace(0, np.pi, 200)), np.sin(np.linspace(0, np.pi, 200)), np.zeros(200)])
colours, terms = cs.shade(normals, views=[0, 1, 0], lights=[0.5, 0.7, 1], shading=cs.preset("fig8c"))
print("s_c along a half circle of normals: max", terms["s_c"].max().round(3))
print("wrote", ", ".join(p.name for p in sorted(out.iterdir())))
