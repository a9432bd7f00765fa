#!/usr/bin/env python3
"""Pictures and the immersed-part table of the hole-forming punches, each reading.

    python3 tools/plot_shapes.py [--clod build/clod] [--out docs/img/shapes] [--table FILE]

For every reading below it runs `clod shape KIND ... --immersion 0.03,0.04,0.05 --ascii`,
reads the STL back and draws docs/img/shapes/NAME.png (isometric, lateral x-z and frontal y-z
views, with the soil lines at 30, 40 and 50 mm above the tip), draws the three default devices
side by side (punches.png), and prints the Markdown table of docs/shapes.md: the volume, the
frontal area (shadow along x, the direction of travel) and the contact surface of the part
within 30, 40 and 50 mm of the tip, as Clod computes them (src/geometry/immersion.hpp). Python
only draws and formats what `clod shape` measured. Needs numpy and matplotlib (Debian:
python3-matplotlib).
"""

import argparse
import os
import struct
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

DEPTHS = (0.030, 0.040, 0.050)  # m above the tip: the table's soil lines

# (file name, title, clod shape arguments). The first of each kind is its default reading.
READINGS = [
    ("square", "square (default: 6 mm pyramid tip)", ["punch-square"]),
    ("square-flat", "square, flat end (tip_length 0)", ["punch-square", "--tip-length", "0"]),
    ("square-pyramid30", "square, 30 mm pyramid (before issue 10)",
     ["punch-square", "--tip-length", "0.03"]),
    ("cone", "cone (default: frustum, 12 mm tip)", ["punch-cone"]),
    ("cone-tipped", "cone: cylinder + 30 mm cone (tip_width 0, tip_length 0.03)",
     ["punch-cone", "--tip-width", "0", "--tip-length", "0.03"]),
    ("cone-full", "cone, pointed over 74 mm (before issue 10)", ["punch-cone", "--tip-width", "0"]),
    ("bionic", "bionic (default: mapping equal)", ["punch-bionic"]),
    ("bionic-stretched", "bionic, mapping stretched (before issue 10)",
     ["punch-bionic", "--mapping", "stretched"]),
]
COLOURS = {"square": "#8c9bb0", "cone": "#b0a18c", "bionic": "#8cb096"}


def read_stl(path):
    """Triangles of an STL file as an (n, 3, 3) array (binary or ASCII)."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) >= 84:
        (n,) = struct.unpack_from("<I", data, 80)
        if 84 + 50 * n == len(data):
            record = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
            return np.frombuffer(data, dtype=record, count=n, offset=84)["corners"].astype(float)
    corners = [
        [float(v) for v in line.split()[1:4]]
        for line in data.decode("ascii", errors="replace").splitlines()
        if line.strip().lower().startswith("vertex")
    ]
    if not corners or len(corners) % 3:
        sys.exit(f"{path}: not a readable STL file")
    return np.array(corners).reshape(-1, 3, 3)


def shade(tris, light=(0.4, -0.7, 0.6)):
    """Lambert shading of each triangle by its normal (two-sided, with an ambient floor)."""
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    light = np.asarray(light) / np.linalg.norm(light)
    return 0.35 + 0.65 * np.clip(n @ light, 0.0, 1.0)


def run_shape(clod, args, path):
    """Writes the STL and returns {depth: (volume, wetted, waterline, frontal)} in SI."""
    depths = ",".join(f"{d:g}" for d in DEPTHS)
    out = subprocess.run([clod, "shape", *args, "--immersion", depths, "--ascii", "--overwrite",
                          "--out", path], check=True, capture_output=True, text=True).stdout
    rows, table = {}, False
    for line in out.splitlines():
        words = line.split()
        if words[:1] == ["depth_m"]:
            table = True
        elif table and len(words) == 5:
            try:
                values = [float(w) for w in words]
            except ValueError:
                table = False
                continue
            rows[values[0]] = tuple(values[1:])
    if len(rows) != len(DEPTHS):
        sys.exit(f"clod shape {' '.join(args)}: no immersion table in its output:\n{out}")
    return rows


def isometric(ax, tris, colour):
    base = np.array(matplotlib.colors.to_rgb(colour))
    edge_alpha = 0.5 if len(tris) < 100 else 0.12  # dense meshes: faint edges
    faces = Poly3DCollection(tris, linewidths=0.2, edgecolors=(0.15, 0.15, 0.15, edge_alpha))
    faces.set_facecolor(np.clip(shade(tris)[:, None] * base, 0, 1))
    ax.add_collection3d(faces)
    lo, hi = tris.reshape(-1, 3).min(0), tris.reshape(-1, 3).max(0)
    centre, half = 0.5 * (lo + hi), 0.5 * (hi - lo).max()
    for axis, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
        setter(centre[axis] - half, centre[axis] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=18, azim=-58)
    ax.tick_params(labelsize=6)
    ax.set_xlabel("x", fontsize=7, labelpad=-8)
    ax.set_ylabel("y", fontsize=7, labelpad=-8)
    ax.set_zlabel("z", fontsize=7, labelpad=-8)


def silhouette(ax, tris, colour, across, label):
    """The projection onto (across, z): every triangle filled, the soil lines dashed."""
    for t in tris:  # a hairline in the fill colour hides the seams between triangles
        ax.fill(t[:, across], t[:, 2], facecolor=colour, edgecolor=colour, linewidth=0.4)
    tip = tris[:, :, 2].min()
    for d in DEPTHS:
        ax.axhline(tip + 1e3 * d, color="#6b4f2a", linewidth=0.7, linestyle="--")
        ax.text(21.5, tip + 1e3 * d + 0.8, f"{1e3 * d:.0f}", fontsize=6, ha="right",
                color="#6b4f2a")
    ax.set_aspect("equal")
    ax.set_xlim(-22, 22)
    ax.set_ylim(-78, 4)
    ax.tick_params(labelsize=6)
    ax.set_xlabel(label, fontsize=7)
    ax.grid(True, linewidth=0.3)


def picture(name, title, tris, path):
    colour = COLOURS[name.split("-")[0]]
    fig = plt.figure(figsize=(6.4, 2.9))
    iso = fig.add_subplot(1, 3, 1, projection="3d")
    isometric(iso, tris, colour)
    side = fig.add_subplot(1, 3, 2)
    silhouette(side, tris, colour, 0, "x (mm), travel; soil at -x")
    side.set_ylabel("z (mm); soil lines: mm above the tip", fontsize=7)
    front = fig.add_subplot(1, 3, 3)
    silhouette(front, tris, colour, 1, "y (mm), axle")
    fig.suptitle(title, fontsize=9)
    fig.subplots_adjust(left=0.02, right=0.98, top=0.86, bottom=0.16, wspace=0.35)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def overview(meshes, path):
    fig = plt.figure(figsize=(7.5, 3.0))
    for i, (name, tris) in enumerate(meshes):
        ax = fig.add_subplot(1, 3, i + 1, projection="3d")
        isometric(ax, tris, COLOURS[name])
        ax.set_title(name, fontsize=9)
    fig.subplots_adjust(left=0.0, right=1.0, top=0.92, bottom=0.03, wspace=0.05)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def cells(values, scale, digits):
    return " / ".join(f"{scale * v:.{digits}f}" for v in values)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clod", default="build/clod")
    parser.add_argument("--out", default="docs/img/shapes", help="folder for the pictures")
    parser.add_argument("--table", help="also write the Markdown table to this file")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    lines = ["| reading | volume (cm³) | frontal area (cm²) | contact surface (cm²) |",
             "|---|---:|---:|---:|"]
    defaults = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, title, shape_args in READINGS:
            stl = os.path.join(tmp, name + ".stl")
            rows = run_shape(args.clod, shape_args, stl)
            tris = read_stl(stl) * 1e3  # mm
            picture(name, title, tris, os.path.join(args.out, name + ".png"))
            if name in COLOURS:
                defaults.append((name, tris))
            at = [rows[d] for d in DEPTHS]
            lines.append(f"| [{name}](img/shapes/{name}.png) `{' '.join(shape_args)}` | "
                         f"{cells([r[0] for r in at], 1e6, 1)} | "
                         f"{cells([r[3] for r in at], 1e4, 2)} | "
                         f"{cells([r[1] for r in at], 1e4, 1)} |")
    overview(defaults, os.path.join(args.out, "punches.png"))
    table = "\n".join(lines) + "\n"
    print(table)
    if args.table:
        with open(args.table, "w") as f:
            f.write(table)
    print(f"wrote {len(READINGS) + 1} pictures in {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
