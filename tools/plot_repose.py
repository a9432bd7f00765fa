#!/usr/bin/env python3
"""Picture of an angle-of-repose measurement, as written by `clod repose --plot FILE.png`.

    plot_repose.py PROFILES.json OUT.png [--dpi N]

PROFILES.json is the object `clod repose` prints with --json plus the particles ("particles":
the pile, "ignored": those left out) and each direction's surface profile
("per_direction"[k]["profile"] with r, h, used). Lengths in the file are metres; the picture
is in millimetres, at equal scales on both axes so that the drawn slopes are the real ones.

Panels: a side view of the whole pile along direction 1 with the fitted lines of direction 1
and of the opposite direction; a top view with the axis and the measurement directions; and
for up to 8 directions one panel each (the particles of the direction's vertical cut, its
profile, the points used in the fit, the fitted line and its angle). With more directions the
profiles are overlaid in one panel and the angles are plotted against the azimuth.

Needs matplotlib and numpy (Debian: python3-matplotlib, python3-numpy).
"""
import argparse
import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

MM = 1e3


def circles(ax, x, y, r, **style):
    """Spheres as circles of their true size (data units) in a side or top view."""
    if len(x) == 0:
        return None
    d = 2 * np.asarray(r)
    coll = EllipseCollection(d, d, np.zeros_like(d), units="xy",
                             offsets=np.column_stack([x, y]),
                             offset_transform=ax.transData, **style)
    ax.add_collection(coll)
    return coll


def fitted_line(d, sign=1.0):
    """Solid over the fitted radii, dashed from the axis to the plate."""
    r_toe = d["intercept"] / -d["slope"] if d["slope"] < 0 else d["r_max"]
    full = np.array([0.0, r_toe])
    fit = np.array([d["r_min"], d["r_max"]])
    return (sign * full * MM, (d["intercept"] + d["slope"] * full) * MM,
            sign * fit * MM, (d["intercept"] + d["slope"] * fit) * MM)


def cut(data, azimuth_deg, side=1):
    """Particles of the vertical cut through the axis along an azimuth (s >= 0 on `side`)."""
    p = data["particles"]
    x0, y0 = data["axis"]
    a = math.radians(azimuth_deg)
    dx, dy = np.asarray(p["x"]) - x0, np.asarray(p["y"]) - y0
    s = dx * math.cos(a) + dy * math.sin(a)
    t = -dx * math.sin(a) + dy * math.cos(a)
    keep = (np.abs(t) <= data["strip_half_width"]) & (side * s >= 0)
    return s[keep], np.asarray(p["z"])[keep] - data["plate_z"], np.asarray(p["r"])[keep]


def side_view(ax, data, colors):
    p, dirs = data["particles"], data["per_direction"]
    x0, y0 = data["axis"]
    a = math.radians(dirs[0]["azimuth"])
    s = (np.asarray(p["x"]) - x0) * math.cos(a) + (np.asarray(p["y"]) - y0) * math.sin(a)
    circles(ax, s * MM, (np.asarray(p["z"]) - data["plate_z"]) * MM, np.asarray(p["r"]) * MM,
            facecolors="0.75", edgecolors="0.45", linewidths=0.2, alpha=0.5)
    ig = data["ignored"]
    if ig["x"]:
        si = (np.asarray(ig["x"]) - x0) * math.cos(a) + (np.asarray(ig["y"]) - y0) * math.sin(a)
        circles(ax, si * MM, (np.asarray(ig["z"]) - data["plate_z"]) * MM,
                np.asarray(ig["r"]) * MM, facecolors="tab:red", edgecolors="darkred",
                linewidths=0.3, alpha=0.8)
    n = len(dirs)
    pairs = [(0, 1.0)] + ([(n // 2, -1.0)] if n % 2 == 0 else [])
    for k, sign in pairs:
        fx, fy, sx, sy = fitted_line(dirs[k], sign)
        ax.plot(fx, fy, "--", color=colors[k], lw=1)
        ax.plot(sx, sy, "-", color=colors[k], lw=2.5,
                label=f"direction {k + 1} ({dirs[k]['azimuth']:.0f}°): {dirs[k]['angle']:.2f}°")
    ax.axhline(0, color="k", lw=1)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("distance from the axis along direction 1 [mm]")
    ax.set_ylabel("height above the plate [mm]")
    ax.set_title("side view of the pile (ignored particles in red)")
    ax.legend(loc="upper right", fontsize=8)


def top_view(ax, data, colors):
    p = data["particles"]
    z = (np.asarray(p["z"]) - data["plate_z"]) * MM
    order = np.argsort(z)  # higher particles drawn last, on top
    coll = circles(ax, np.asarray(p["x"])[order] * MM, np.asarray(p["y"])[order] * MM,
                   np.asarray(p["r"])[order] * MM, cmap="viridis", linewidths=0)
    coll.set_array(z[order])
    plt.colorbar(coll, ax=ax, shrink=0.8, label="centre height [mm]")
    ig = data["ignored"]
    if ig["x"]:
        circles(ax, np.asarray(ig["x"]) * MM, np.asarray(ig["y"]) * MM, np.asarray(ig["r"]) * MM,
                facecolors="tab:red", edgecolors="darkred", linewidths=0.3)
    x0, y0 = (c * MM for c in data["axis"])
    for k, d in enumerate(data["per_direction"]):
        a = math.radians(d["azimuth"])
        e = d["extent"] * MM
        ax.plot([x0, x0 + e * math.cos(a)], [y0, y0 + e * math.sin(a)], color=colors[k], lw=1.5)
        if len(data["per_direction"]) <= 8:
            ax.annotate(str(k + 1), (x0 + 1.08 * e * math.cos(a), y0 + 1.08 * e * math.sin(a)),
                        ha="center", va="center", fontsize=9, color=colors[k])
    ax.plot([x0], [y0], "k+", ms=12, mew=2)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("top view: axis (+) and directions")


def direction_panel(ax, data, k, color):
    d = data["per_direction"][k]
    s, z, r = cut(data, d["azimuth"])
    circles(ax, s * MM, z * MM, r * MM, facecolors="0.85", edgecolors="0.55", linewidths=0.2)
    prof = d["profile"]
    pr, ph, used = np.asarray(prof["r"]) * MM, np.asarray(prof["h"]) * MM, np.asarray(prof["used"])
    ax.plot(pr[~used], ph[~used], "o", ms=3, color="k", label="profile (highest top per bin)")
    ax.plot(pr[used], ph[used], "o", ms=4, color=color, label="points fitted")
    fx, fy, sx, sy = fitted_line(d)
    ax.plot(fx, fy, "--", color=color, lw=1)
    ax.plot(sx, sy, "-", color=color, lw=2)
    lo, hi = data["fit_range"]
    for f in (lo, hi):
        ax.axhline(f * data["pile_height"] * MM, color="0.5", lw=0.6, ls=":")
    ax.axhline(0, color="k", lw=1)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title(f"direction {k + 1}, azimuth {d['azimuth']:.1f}°: "
                 f"{d['angle']:.2f}° ± {d['angle_se']:.2f}°", fontsize=10)
    ax.set_xlabel("r [mm]")
    ax.set_ylabel("h [mm]")


def overlay_panels(ax_profiles, ax_angles, data, colors):
    for k, d in enumerate(data["per_direction"]):
        prof = d["profile"]
        ax_profiles.plot(np.asarray(prof["r"]) * MM, np.asarray(prof["h"]) * MM, ".", ms=2,
                         color=colors[k])
        _, _, sx, sy = fitted_line(d)
        ax_profiles.plot(sx, sy, "-", color=colors[k], lw=1)
    ax_profiles.set_aspect("equal")
    ax_profiles.set_xlabel("r [mm]")
    ax_profiles.set_ylabel("h [mm]")
    ax_profiles.set_title("all profiles and fitted lines")
    az = [d["azimuth"] for d in data["per_direction"]]
    an = [d["angle"] for d in data["per_direction"]]
    ax_angles.plot(az, an, "o-", color="tab:blue")
    ax_angles.axhline(data["mean_angle"], color="k", lw=1, ls="--", label="mean")
    ax_angles.set_xlabel("azimuth [°]")
    ax_angles.set_ylabel("angle of repose [°]")
    ax_angles.set_title("angle per direction")
    ax_angles.legend()


def main():
    parser = argparse.ArgumentParser(description="Picture of a `clod repose` measurement.")
    parser.add_argument("profiles", help="JSON written by clod repose --plot")
    parser.add_argument("png", help="picture to write")
    parser.add_argument("--dpi", type=int, default=110, help="resolution (default 110)")
    args = parser.parse_args()
    with open(args.profiles) as f:
        data = json.load(f)
    n = len(data["per_direction"])
    cmap = plt.get_cmap("tab10" if n <= 10 else "hsv")
    colors = [cmap(k % 10 if n <= 10 else k / n) for k in range(n)]
    panel_rows = (n + 1) // 2 if n <= 8 else 1
    fig = plt.figure(figsize=(13, 4.6 * (1 + panel_rows)))
    grid = fig.add_gridspec(1 + panel_rows, 2, width_ratios=[1.6, 1])
    side_view(fig.add_subplot(grid[0, 0]), data, colors)
    top_view(fig.add_subplot(grid[0, 1]), data, colors)
    if n <= 8:
        for k in range(n):
            direction_panel(fig.add_subplot(grid[1 + k // 2, k % 2]), data, k, colors[k])
    else:
        overlay_panels(fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1]), data, colors)
    fig.suptitle(f"angle of repose {data['mean_angle']:.2f}° ± {data['spread']:.2f}° "
                 f"({n} directions; fit between {100 * data['fit_range'][0]:.0f} % and "
                 f"{100 * data['fit_range'][1]:.0f} % of the height "
                 f"{data['pile_height'] * MM:.1f} mm)\n{data['source']}, t = {data['time']:g} s",
                 fontsize=12, multialignment="center")
    fig.tight_layout()
    fig.savefig(args.png, dpi=args.dpi)


if __name__ == "__main__":
    main()
