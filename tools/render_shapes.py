#!/usr/bin/env python3
"""Render the three hole-forming punches side by side from their STL files.

    clod shape punch-square --out square.stl
    clod shape punch-cone   --out cone.stl
    clod shape punch-bionic --out bionic.stl
    python3 tools/render_shapes.py square.stl cone.stl bionic.stl --out docs/img/punches.png

Top row: shaded isometric views. Bottom row: the lateral view (the x-z plane, the wheel's
plane) in millimetres with the bionic punch's Eq. 8 contour, as mapped in
src/geometry/shapes.hpp, drawn over its mesh outline. Needs numpy and matplotlib (Debian:
python3-matplotlib); the STL reader here handles ASCII and binary files.
"""

import argparse
import struct
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

# Eq. 8 of the study and the punch's main dimensions (m), as in src/geometry/shapes.hpp.
P1, P2, P3, P4 = 7.144e-7, 2.328e-4, -0.1561, 34.51
LENGTH, WIDTH = 0.074, 0.0363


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


def bionic_contour_mm(samples=200):
    """The mapped Eq. 8 contour: x = W/2 - w(s), z = -s (mm)."""
    disc = P2 * P2 - 3 * P1 * P3
    x_min = -P3 / (P2 + np.sqrt(disc))
    f = lambda x: ((P1 * x + P2) * x + P3) * x + P4  # noqa: E731
    s = np.linspace(0.0, LENGTH, samples)
    w = WIDTH * (f(x_min * s / LENGTH) - f(x_min)) / (f(0.0) - f(x_min))
    return 1e3 * (0.5 * WIDTH - w), -1e3 * s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("square")
    parser.add_argument("cone")
    parser.add_argument("bionic")
    parser.add_argument("--out", default="docs/img/punches.png")
    parser.add_argument("--scale", type=float, default=1000.0, help="file units to mm (default m)")
    args = parser.parse_args()

    names = ["square", "cone", "bionic"]
    meshes = [read_stl(p) * args.scale for p in (args.square, args.cone, args.bionic)]
    colours = ["#8c9bb0", "#b0a18c", "#8cb096"]

    fig = plt.figure(figsize=(12, 9.2))
    for i, (name, tris, colour) in enumerate(zip(names, meshes, colours)):
        ax = fig.add_subplot(2, 3, i + 1, projection="3d")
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
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_zlabel("z (mm)", labelpad=2)
        size = hi - lo
        ax.set_title(f"{name} punch\n{size[0]:.1f} x {size[1]:.1f} x {size[2]:.1f} mm, "
                     f"{len(tris)} triangles", fontsize=10)

        # Lateral view: the silhouette in the x-z plane, every triangle projected.
        side = fig.add_subplot(2, 3, i + 4)
        for t in tris:
            side.fill(t[:, 0], t[:, 2], color=colour, alpha=0.9, linewidth=0)
        if name == "bionic":
            x, z = bionic_contour_mm()
            side.plot(x, z, "k--", linewidth=1.2, label="Eq. 8, mapped")
            side.legend(loc="lower left", fontsize=8)
        side.set_aspect("equal")
        side.set_xlim(-25, 25)
        side.set_ylim(-78, 4)
        side.set_xlabel("x (mm): travel direction")
        side.set_ylabel("z (mm): root 0, tip -74")
        side.grid(True, linewidth=0.3)
        side.set_title(f"{name}: lateral view (x-z)", fontsize=10)

    fig.suptitle("Hole-forming punches of the study (74 x 36.3 x 30 mm), as generated by "
                 "`clod shape`", fontsize=12, y=0.985)
    fig.subplots_adjust(left=0.04, right=0.96, top=0.88, bottom=0.06, hspace=0.28, wspace=0.3)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
