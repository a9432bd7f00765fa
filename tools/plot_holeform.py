#!/usr/bin/env python3
"""Figures and report of a `clod holeform` folder (called by `clod report DIR`).

Reads DIR/metrics.json and, per device, DIR/DEVICE/{forces,mechanism,section,particles}.csv,
seeder.xml and run.json; writes DIR/figures/*.png, DIR/report.md and DIR/report.html. The
figures follow the study's (Figures 12-16): sections coloured by layer, velocity vectors at the
jaw-opening event and as the punch leaves the soil, force-time curves and the maximum forces.
The report's tables use one unit system: mm, mm^2, N, m/s, s (and deg for the jaw). Every path
it writes is relative to DIR, so the folder can be moved.
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402

try:
    import markdown  # report.html; a hand-written converter broke on captions with "("
except ImportError:
    markdown = None

LAYER_COLOURS = {2: "#3b6fd1", 1: "#e07bb5", 0: "#e8c547"}  # upper blue, middle pink, lower yellow
LAYER_NAMES = {2: "upper", 1: "middle", 0: "lower"}
DEVICE_COLOURS = {"square": "#c0392b", "cone": "#2980b9", "bionic": "#27ae60"}

# The study's bed (Section 2.9), for the caveats: what a scaled folder differs in.
STUDY_RADIUS = 1.0e-3  # m, nominal particle radius
STUDY_BIN = (0.600, 0.150, 0.050)  # m, length (travel), width, depth


def read_frames(path, wanted=None):
    """{time: array of rows [id, x, y, z, vx, vy, vz, radius, tag]} of a particles.csv file."""
    frames = {}
    with open(path) as f:
        header = f.readline().strip().split(",")
        col = {name: k for k, name in enumerate(header)}
        keys = ["id", "x", "y", "z", "vx", "vy", "vz", "radius", "tag"]
        idx = [col[k] for k in keys]
        for line in f:
            fields = line.rstrip("\n").split(",")
            t = float(fields[col["time"]])
            if wanted is not None and t not in wanted:
                continue
            frames.setdefault(t, []).append([float(fields[k]) for k in idx])
    return {t: np.array(rows) for t, rows in frames.items()}


def frame_times(path):
    times = []
    with open(path) as f:
        f.readline()
        last = None
        for line in f:
            t = float(line.split(",", 1)[0])
            if t != last:
                times.append(t)
                last = t
    return times


def read_forces(path, offset):
    series = {}
    with open(path) as f:
        f.readline()
        for line in f:
            t, mesh, fx, fy, fz = line.split(",")[:5]
            series.setdefault(mesh, []).append((float(t) + offset, float(fx), float(fy), float(fz)))
    return {m: np.array(v) for m, v in series.items()}


def read_mechanism(path, offset):
    with open(path) as f:
        header = f.readline().strip().split(",")
        data = np.loadtxt(f, delimiter=",", ndmin=2)
    data[:, 0] += offset
    return header, data


def happened(t):
    """An event time, or None for one that did not happen (null, or a negative sentinel)."""
    return t if t is not None and t >= 0.0 else None


def when(t):
    """A time in s for the tables, "never" for an event that did not happen (not -1.000)."""
    return "never" if happened(t) is None else f"{t:.3f}"


def finish_time_plot(fig, axes, ylabels, figures, made, name, caption):
    """Labels, legend and grid of a time-series figure (one or more panels sharing the time axis);
    saves it and lists it for the report."""
    axes = list(np.atleast_1d(axes))
    ylabels = [ylabels] if isinstance(ylabels, str) else ylabels
    for ax, ylabel in zip(axes, ylabels):
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)  # the colours are the same devices in every panel
    axes[-1].set_xlabel("time (s, study clock)")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, name), dpi=130)
    plt.close(fig)
    made.append((name, caption))


def main(folder):
    if markdown is None:  # fail before the minutes of drawing, not after
        sys.exit("plot_holeform.py: report.html needs Python's markdown module: install "
                 "python3-markdown (Debian) for the interpreter that runs this script")
    with open(os.path.join(folder, "metrics.json")) as f:
        metrics = json.load(f)
    # The study's order (square, cone, bionic) first: metrics.json's keys come sorted.
    present = list(metrics["devices"].keys())
    devices = [d for d in ("square", "cone", "bionic") if d in present] + \
        [d for d in present if d not in ("square", "cone", "bionic")]
    # Devices of other names (another reading, a punch from an STL file) take the next colours.
    extra = iter(["#8e44ad", "#d35400", "#16a085", "#7f8c8d", "#2c3e50", "#f39c12"] * 4)
    for d in devices:
        DEVICE_COLOURS.setdefault(d, next(extra))
    offset = metrics["layout"]["start_time"]
    figures = os.path.join(folder, "figures")
    os.makedirs(figures, exist_ok=True)
    surface = metrics["bed"]["surface"]
    made = []

    # Force-time curves of all devices (Figure 16's data as curves): the resultant, and beside it
    # the draft (Fx) and vertical (Fz) components, which the resultant alone hides.
    # With replicates, each curve is their mean with a band of +- one sd.
    reps = replicates(folder, metrics)
    spread_text = (f" Curves: mean over {len(reps)} replicates (beds of different seeds), band: +- one sd."
                   if len(reps) > 1 else " One replicate: the pass-to-pass scatter is not shown.")
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for d in devices:
        curves = {"total": [], "jaw": [], "fx": [], "fz": []}
        for path, m in reps:
            forces = read_forces(os.path.join(path, d, "forces.csv"), m["layout"]["start_time"])
            total = forces["punch0"][:, 1:4] + forces["jaw0"][:, 1:4]
            t = forces["punch0"][:, 0]
            curves["total"].append((t, np.linalg.norm(total, axis=1)))
            curves["jaw"].append((forces["jaw0"][:, 0], np.linalg.norm(forces["jaw0"][:, 1:4], axis=1)))
            curves["fx"].append((t, total[:, 0]))
            curves["fz"].append((t, total[:, 2]))
        c = DEVICE_COLOURS.get(d, None)
        band(axes[0], curves["total"], c, f"{d}: punch + jaw")
        band(axes[0], curves["jaw"], c, f"{d}: jaw", ls=":", lw=1)
        band(axes[1], curves["fx"], c, d)
        band(axes[2], curves["fz"], c, d)
    for ax in axes[1:]:
        ax.axhline(0.0, color="k", lw=0.5)
    axes[0].set_title("Soil force on the hole-forming device")
    finish_time_plot(fig, axes, ["resultant force (N)", "Fx, along the travel (N)", "Fz, vertical (N)"],
                     figures, made, "force_time.png",
                     "Soil force on punch + jaw: resultant (top; dotted: on the jaw alone), horizontal "
                     "component Fx (middle; negative: against the travel, the draft) and vertical component "
                     "Fz (bottom; positive: pushing the device up)." + spread_text)

    # Maximum forces against the study's.
    fig, ax = plt.subplots(figsize=(6, 4))
    x = np.arange(len(devices))
    force = [mean_sd(values(reps, d, lambda m: m["force"]["device"]["max"])) for d in devices]
    clod = [f[0] for f in force]
    study = [metrics["devices"][d]["study"]["max_force"] for d in devices]
    ax.bar(x - 0.2, clod, 0.4, label="Clod" + (f" (mean +- sd, {len(reps)} replicates)" if len(reps) > 1 else ""),
           color=[DEVICE_COLOURS.get(d) for d in devices], yerr=[f[1] for f in force] if len(reps) > 1 else None,
           capsize=4)
    ax.bar(x + 0.2, study, 0.4, label="study (Fig. 16)", color="#999999")
    for k in range(len(devices)):
        ax.text(x[k] - 0.2, clod[k], f"{clod[k]:.2f}", ha="center", va="bottom", fontsize=8)
        ax.text(x[k] + 0.2, study[k], f"{study[k]:.2f}", ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x, devices)
    ax.set_ylabel("maximum resultant force (N)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "max_force.png"), dpi=130)
    plt.close(fig)
    made.append(("max_force.png", "Maximum resultant force (N) over the pass, Clod beside the study"
                 + (f"; error bars: +- one sd over {len(reps)} replicates." if len(reps) > 1 else
                    "; one replicate, so no error bars.")))
    orderings_figure(metrics, devices, figures, made)

    # Jaw angle over time with the detected events.
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for d in devices:
        curves = []
        for path, m in reps:
            header, data = read_mechanism(os.path.join(path, d, "mechanism.csv"), m["layout"]["start_time"])
            curves.append((data[:, 0], np.degrees(data[:, header.index("jaw0_hinge.position")])))
        band(ax, curves, DEVICE_COLOURS.get(d), d)
        jaw = metrics["devices"][d]["jaw"]
        for key, marker in (("opens", "^"), ("closes", "v")):
            if happened(jaw[key]) is not None:
                ax.plot([jaw[key]], [jaw["open_threshold_deg"]], marker, color=DEVICE_COLOURS.get(d))
    ev = metrics["devices"][devices[0]]["events"]
    for key, label in (("tip_enters_soil", "enters"), ("tip_lowest", "lowest"), ("tip_leaves_soil", "leaves")):
        ax.axvline(ev[key], color="k", lw=0.6, ls="--")
        ax.text(ev[key], ax.get_ylim()[1], label, fontsize=7, rotation=90, va="top")
    finish_time_plot(fig, ax, "jaw opening (deg)", figures, made, "jaw_angle.png",
                     "Jaw opening angle (deg) from the mechanism; triangles: detected opening and closing"
                     + (" in replicate 1." + spread_text if len(reps) > 1 else "."))

    # Sections after the pass coloured by layer (Figures 12 and 13).
    n = len(devices)
    side, side_axes = plt.subplots(n, 1, figsize=(9, 2.6 * n), squeeze=False)
    top, top_axes = plt.subplots(n, 1, figsize=(9, 2.6 * n), squeeze=False)
    hole_x = metrics["layout"]["hole_centre"][0]
    hole_y = metrics["layout"]["hole_centre"][1]
    setups = {}
    for k, d in enumerate(devices):
        m = metrics["devices"][d]
        path = os.path.join(folder, d, "particles.csv")
        times = frame_times(path)
        frames = read_frames(path, {times[0], times[-1]})
        before, after = frames[times[0]], frames[times[-1]]
        setups[d] = pass_setup(folder, metrics, d, before)
        half = metrics["devices"][d]["velocity"]["section_half_width"]
        # Side view: the slab |y - y_hole| < half width, final state.
        s = after[np.abs(after[:, 2] - hole_y) < half]
        ax = side_axes[k][0]
        for tag in (0, 1, 2):
            sel = s[s[:, 8] == tag]
            ax.scatter(sel[:, 1] * 1e3, sel[:, 3] * 1e3, s=2.0, color=LAYER_COLOURS[tag], label=LAYER_NAMES[tag])
        dz = m["disturbance"]["side_view"]
        if dz["length"] > 0:
            for xv in dz["x"]:
                ax.axvline(xv * 1e3, color="k", ls="--", lw=0.8)
        ax.set_title(f"{d}: vertical section through the hole after the pass (dashed: disturbed zone)", fontsize=9)
        ax.set_aspect("equal")
        ax.set_ylabel("z (mm)")
        ax.set_xlim((hole_x - 0.1) * 1e3, (hole_x + 0.1) * 1e3)
        # Top view: a horizontal slab at half the hole depth, final state.
        depth = max(m["surface"]["hole"]["depth"], 0.01)
        z0 = surface - 0.5 * depth
        t = after[np.abs(after[:, 3] - z0) < 0.003]
        ax = top_axes[k][0]
        for tag in (0, 1, 2):
            sel = t[t[:, 8] == tag]
            ax.scatter(sel[:, 1] * 1e3, sel[:, 2] * 1e3, s=2.0, color=LAYER_COLOURS[tag], label=LAYER_NAMES[tag])
        moved = displaced(before, after, m["disturbance"]["threshold"])
        if len(moved) > 2:
            hull = convex_hull(moved[:, 1:3] * 1e3)
            ax.plot(np.append(hull[:, 0], hull[0, 0]), np.append(hull[:, 1], hull[0, 1]), "k--", lw=0.9)
        ax.set_title(f"{d}: horizontal section at {1e3 * z0:.0f} mm after the pass (dashed: outline of the "
                     "disturbed zone, top view)", fontsize=9)
        ax.set_aspect("equal")
        ax.set_ylabel("y (mm)")
        ax.set_xlim((hole_x - 0.1) * 1e3, (hole_x + 0.1) * 1e3)
    for axes in (side_axes, top_axes):
        axes[-1][0].set_xlabel("x (mm), travel towards +x")
        axes[0][0].legend(loc="upper right", fontsize=7, markerscale=4)
    side.tight_layout()
    side.savefig(os.path.join(figures, "section_side.png"), dpi=130)
    top.tight_layout()
    top.savefig(os.path.join(figures, "section_top.png"), dpi=130)
    plt.close(side)
    plt.close(top)
    which = f" Replicate 1 of {len(reps)} (a section is one pass's)." if len(reps) > 1 else ""
    made.append(("section_side.png",
                 "Vertical section through the hole after the pass, by layer (study Fig. 13)." + which))
    made.append(("section_top.png", "Horizontal section after the pass, by layer (study Fig. 12)." + which))

    height_maps(folder, metrics, devices, figures, made, len(reps))
    velocity_maps(folder, metrics, devices, offset, figures, made)
    write_report(folder, metrics, devices, made, setups)


def top_height_grid(frame, cell, x0, y0, nx, ny):
    """The highest particle top per cell of an nx x ny grid from (x0, y0) (NaN where a cell is
    empty); rows as read_frames gives them."""
    grid = np.full((ny, nx), np.nan)
    i = np.floor((frame[:, 1] - x0) / cell).astype(int)
    j = np.floor((frame[:, 2] - y0) / cell).astype(int)
    top = frame[:, 3] + frame[:, 7]
    inside = (i >= 0) & (i < nx) & (j >= 0) & (j < ny)
    for a, b, z in zip(i[inside], j[inside], top[inside]):
        if not z <= grid[b, a]:  # NaN or lower
            grid[b, a] = z
    return grid


def height_maps(folder, metrics, devices, figures, made, count):
    """The surface after the pass as a height map around the hole (above or below the original
    surface, mm), on a grid of two mean diameters as the hole and ridge metrics use, one colour
    scale for all devices. Particles wholly above the surface that still move faster than
    0.05 m/s (on the tool, in flight) are left out, as in the metrics."""
    surface = metrics["bed"]["surface"]
    hole_x = metrics["layout"]["hole_centre"][0]
    maps = {}
    for d in devices:
        path = os.path.join(folder, d, "particles.csv")
        times = frame_times(path)
        frames = read_frames(path, {times[0], times[-1]})
        before, after = frames[times[0]], frames[times[-1]]
        cell = 4.0 * float(np.mean(before[:, 7]))
        y0, y1 = (before[:, 2] - before[:, 7]).min(), (before[:, 2] + before[:, 7]).max()
        x0 = hole_x - 0.1
        nx, ny = int(math.ceil(0.2 / cell)), int(math.ceil((y1 - y0) / cell))
        speed = np.linalg.norm(after[:, 4:7], axis=1)
        resting = ~((after[:, 3] - after[:, 7] > surface) & (speed > 0.05))
        grid = top_height_grid(after[resting], cell, x0, y0, nx, ny)
        maps[d] = (1e3 * (grid - surface), [1e3 * x0, 1e3 * (x0 + nx * cell), 1e3 * y0, 1e3 * (y0 + ny * cell)])
    finite = np.concatenate([m[np.isfinite(m)] for m, _ in maps.values()])
    limit = float(np.max(np.abs(finite))) if finite.size else 1.0
    n = len(devices)
    fig, axes = plt.subplots(n, 1, figsize=(9, 0.4 + 3.0 * n), squeeze=False, layout="constrained")
    for k, d in enumerate(devices):
        grid, extent = maps[d]
        ax = axes[k][0]
        image = ax.imshow(grid, origin="lower", extent=extent, cmap="RdBu_r", vmin=-limit, vmax=limit,
                          interpolation="nearest")
        hole = metrics["devices"][d]["surface"]["hole"]
        ax.set_title(f"{d}: hole {1e3 * hole['length']:.0f} x {1e3 * hole['width']:.0f} mm, "
                     f"{1e3 * hole['depth']:.1f} mm deep; ridge "
                     f"{1e3 * metrics['devices'][d]['surface']['ridge']['height']:.1f} mm", fontsize=9)
        ax.set_ylabel("y (mm)")
        ax.set_aspect("equal")
    axes[-1][0].set_xlabel("x (mm), travel towards +x")
    fig.colorbar(image, ax=axes[:, 0].tolist(), label="surface after the pass minus the original surface (mm)")
    fig.savefig(os.path.join(figures, "surface_height.png"), dpi=130)
    plt.close(fig)
    made.append(("surface_height.png",
                 "The soil surface after the pass around the hole: the highest particle top per cell of two mean "
                 "diameters, above (red) or below (blue) the original surface, one colour scale for all devices"
                 + (f"; replicate 1 of {count}." if count > 1 else ".")))


def draw_tool_outline(ax, path, time):
    """The tools cut by the section plane at the section frame `time` (pass clock), from
    section_meshes.csv (a pass run before it existed has none: nothing drawn, False)."""
    if not os.path.exists(path):
        return False
    rows = {}
    with open(path) as f:
        f.readline()
        for line in f:
            t, mesh, *xyz = line.rstrip("\n").split(",")
            rows.setdefault(float(t), []).append((mesh, [float(v) for v in xyz]))
    if not rows:
        return False
    nearest = min(rows, key=lambda v: abs(v - time))
    for mesh, (ax_, _, az, bx, _, bz) in rows[nearest]:
        colour = "#555555" if mesh.startswith("jaw") else "k"
        ax.plot([1e3 * ax_, 1e3 * bx], [1e3 * az, 1e3 * bz], color=colour, lw=1.2)
    return True


def velocity_maps(folder, metrics, devices, offset, figures, made):
    """Velocity vectors on the section through the hole (Figures 14 and 15). Every device is shown
    at the same event time and on one colour scale, so the panels compare like with like: the
    study's Figure 14 shows all devices at 0.44 s, the tip's lowest point here (each jaw opens at
    its own time, or never), and Figure 15 as the tip leaves the soil."""
    events = (("tip_lowest", "velocity_jaw_open.png", "at the tip's lowest point, as the jaw is about to open",
               "study Fig. 14, 0.44 s"),
              ("tip_leaves_soil", "velocity_exit.png", "as the punch leaves the soil", "study Fig. 15, 0.6 s"))
    # The section frames nearest to each event (on the study's clock) and the common top speed.
    shown = {}
    for d in devices:
        path = os.path.join(folder, d, "section.csv")
        stimes = frame_times(path)
        nearest = {key: min(stimes, key=lambda v: abs(v + offset - metrics["devices"][d]["events"][key]))
                   for key, *_ in events}
        frames = read_frames(path, set(nearest.values()))
        for key in nearest:
            shown[key, d] = (nearest[key] + offset, frames[nearest[key]])
    vmax = max(np.linalg.norm(fr[:, 4:7], axis=1).max(initial=0.0) for _, fr in shown.values())
    norm = Normalize(0.0, max(vmax, 1e-3))
    hole_x = metrics["layout"]["hole_centre"][0]
    n = len(devices)
    for key, name, what, study in events:
        fig, axes = plt.subplots(n, 1, figsize=(9, 2.8 * n), squeeze=False, layout="constrained")
        drawn = False
        for k, d in enumerate(devices):
            t, fr = shown[key, d]
            ax = axes[k][0]
            speed = np.linalg.norm(fr[:, 4:7], axis=1)
            moving = speed > 0.01
            ax.scatter(fr[:, 1] * 1e3, fr[:, 3] * 1e3, s=1.0, color="#cccccc")
            ax.quiver(fr[moving, 1] * 1e3, fr[moving, 3] * 1e3, fr[moving, 4], fr[moving, 6], speed[moving],
                      cmap="jet", norm=norm, scale=8.0, width=0.002)
            drawn = draw_tool_outline(ax, os.path.join(folder, d, "section_meshes.csv"), t - offset) or drawn
            jaw = metrics["devices"][d]["jaw"]["opens"]
            jaw_text = "jaw never opens" if happened(jaw) is None else f"jaw opens at {jaw:.3f} s"
            ax.set_title(f"{d}: t = {t:.3f} s, max {speed.max(initial=0.0):.3f} m/s ({jaw_text})", fontsize=9)
            ax.set_aspect("equal")
            ax.set_ylabel("z (mm)")
            ax.set_xlim((hole_x - 0.1) * 1e3, (hole_x + 0.1) * 1e3)
        axes[-1][0].set_xlabel("x (mm)")
        fig.colorbar(ScalarMappable(norm=norm, cmap="jet"), ax=axes[:, 0].tolist(),
                     label="speed (m/s), same scale in both velocity figures")
        fig.savefig(os.path.join(figures, name), dpi=130)
        plt.close(fig)
        frame = sorted({shown[key, d][0] for d in devices})
        frame_text = f"t = {frame[0]:.3f} s" if len(frame) == 1 else \
            ", ".join(f"{d} t = {shown[key, d][0]:.3f} s" for d in devices)
        event = sorted({metrics["devices"][d]["events"][key] for d in devices})
        caption = (f"Particle velocities on the vertical section through the hole {what} ({study}): the section "
                   f"frame at {frame_text}, nearest to the event at {', '.join(f'{e:.3f}' for e in event)} s; all "
                   f"devices on one colour scale, 0 to {norm.vmax:.3f} m/s."
                   + (" Black: the punch's outline in the section plane, grey: the jaw's." if drawn else ""))
        # The table's speeds come from each device's own event frame (its jaw's opening): say so
        # where that is not the frame drawn here.
        metric = {"tip_lowest": "at_jaw_open", "tip_leaves_soil": "at_exit"}[key]
        own = {d: metrics["devices"][d]["velocity"][metric]["time"] for d in devices}
        if any(abs(own[d] - shown[key, d][0]) > 1e-9 for d in devices):
            caption += (" The table's speeds are at each device's own event frame: "
                        + ", ".join(f"{d} {own[d]:.3f} s" for d in devices) + ".")
        made.append((name, caption))


def replicates(folder, metrics):
    """[(subfolder, metrics.json)] of every replicate, the experiment folder itself first (a folder
    of one replicate: just that)."""
    reps = [(folder, metrics)]
    for sub in metrics.get("replicates", {}).get("folders", ["."])[1:]:
        path = os.path.join(folder, sub)
        with open(os.path.join(path, "metrics.json")) as f:
            reps.append((path, json.load(f)))
    return reps


def band(ax, series, color, label, **style):
    """One curve per replicate, drawn as their mean with a band of +- one sd (on the first
    replicate's times; the others are interpolated there). One replicate: its curve."""
    t = series[0][0]
    ys = np.array([np.interp(t, ti, yi) for ti, yi in series])
    mean = ys.mean(axis=0)
    ax.plot(t, mean, color=color, label=label, **style)
    if len(series) > 1:
        sd = ys.std(axis=0, ddof=1)
        ax.fill_between(t, mean - sd, mean + sd, color=color, alpha=0.2, lw=0)


def values(reps, device, value):
    """A metric of one device in every replicate (None where the event did not happen)."""
    out = []
    for _, m in reps:
        v = value(m["devices"][device])
        out.append(None if v is None or (isinstance(v, float) and math.isnan(v)) else v)
    return out


def mean_sd(vs):
    """(mean, sd, count) of the values that are not None; sd 0 for one."""
    got = [v for v in vs if v is not None]
    if not got:
        return None, 0.0, 0
    return float(np.mean(got)), float(np.std(got, ddof=1)) if len(got) > 1 else 0.0, len(got)


def pass_setup(folder, metrics, device, before):
    """What one pass used, for the caveats, read from the pass's own files (so --set overrides are
    included, which the experiment file would miss): the bed from its particles, the wheel from the
    layout and mechanism.csv, the jaw spring from seeder.xml. Lengths in m."""
    layout = metrics["layout"]
    m = metrics["devices"][device]
    r = before[:, 7]
    low = before[:, 1:4] - r[:, None]
    high = before[:, 1:4] + r[:, None]
    hole_y = layout["hole_centre"][1]
    s = {"particles": len(before), "radius": float(np.mean(r)), "radius_min": float(r.min()),
         "radius_max": float(r.max()), "bed_length": float(high[:, 0].max() - low[:, 0].min()),
         "bed_width": float(high[:, 1].max() - low[:, 1].min()),
         "side_gap": float(min(hole_y - low[:, 1].min(), high[:, 1].max() - hole_y))}
    # The axle runs rolling_radius above the surface and the tip is lowest straight under it, so
    # the tip enters where tip_radius cos(omega (t_lowest - t_enters)) = rolling_radius.
    angle = layout["omega"] * (m["events"]["tip_lowest"] - m["events"]["tip_enters_soil"])
    s["tip_radius"] = layout["rolling_radius"] / math.cos(angle)
    s["depth"] = s["tip_radius"] - layout["rolling_radius"]
    header, data = read_mechanism(os.path.join(folder, device, "mechanism.csv"), 0.0)
    s["speed"] = float(np.median(data[:, header.index("travel.rate")]))
    hinge = ElementTree.parse(os.path.join(folder, device, "seeder.xml")).find(".//joint[@name='jaw0_hinge']")
    s["stiffness"] = float(hinge.get("stiffness"))
    s["pretension"] = -s["stiffness"] * float(hinge.get("springref"))  # rest angle below the stop at 0
    s["opening_limit_deg"] = math.degrees(float(hinge.get("range").split()[1]))
    # seeder.jaw.model: half writes the punch's two halves beside the pass scene.
    s["jaw_model"] = "plate"
    if os.path.exists(os.path.join(folder, device, "jaw.stl")):
        # The leading (−x) half opens about +y, the trailing one about −y, the lateral (+y) one
        # about +x (seeder_mjcf).
        s["jaw_model"] = {"0 1 0": "leading half", "1 0 0": "lateral half"}.get(
            " ".join(hinge.get("axis").split()), "trailing half")
    run = os.path.join(folder, device, "run.json")
    if os.path.exists(run):
        with open(run) as f:
            s["seed"] = json.load(f).get("seed")
    return s


def displaced(before, after, threshold):
    """Rows of `before` whose particle (same id) moved more than threshold by `after`."""
    where = {int(r[0]): r for r in after}
    keep = [r for r in before if int(r[0]) in where and np.linalg.norm(where[int(r[0])][1:4] - r[1:4]) > threshold]
    return np.array(keep) if keep else np.zeros((0, 9))


def convex_hull(points):
    """Andrew's monotone chain; points (n, 2) -> hull vertices in order."""
    pts = sorted(map(tuple, points))
    if len(pts) < 3:
        return np.array(pts)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def fixed(digits):
    return lambda v: f"{v:.{digits}f}"


# The metrics table: (row with its unit, value from a device's metrics, key of the study's value
# in metrics["study"] or None, format). SI in metrics.json; mm, mm^2, N, m/s, s here.
TABLE = [
    ("max resultant force on the device (N)", lambda m: m["force"]["device"]["max"], "max_force", fixed(2)),
    ("time of max force (s)", lambda m: m["force"]["device"]["time"], None, when),
    ("jaw opens at (s)", lambda m: m["jaw"]["opens"], None, when),
    ("jaw closes at (s)", lambda m: m["jaw"]["closes"], None, when),
    ("max jaw angle (deg)", lambda m: m["jaw"]["max_angle_deg"], None, fixed(1)),
    ("max particle speed at jaw opening (m/s)", lambda m: m["velocity"]["at_jaw_open"]["max_speed"],
     "max_speed_at_jaw_open", fixed(3)),
    ("max particle speed as the punch leaves (m/s)", lambda m: m["velocity"]["at_exit"]["max_speed"],
     "max_speed_at_exit", fixed(3)),
    ("max speed of particles above the surface (on the tool or in flight) as the punch leaves (m/s)",
     lambda m: m["velocity"]["at_exit"].get("above_surface", {}).get("max_speed"), None, fixed(3)),
    ("displaced particles", lambda m: m["disturbance"]["displaced"], None, fixed(0)),
    ("disturbed area, top view (mm²)", lambda m: 1e6 * m["disturbance"]["top_view"]["area"], None, fixed(0)),
    ("disturbed area, side view (mm²)", lambda m: 1e6 * m["disturbance"]["side_view"]["area"], None, fixed(0)),
    ("upper + middle particles in the lower layer",
     lambda m: m["layer_mixing"]["upper_into_lower"] + m["layer_mixing"]["middle_into_lower"], None, fixed(0)),
    ("hole length (mm)", lambda m: 1e3 * m["surface"]["hole"]["length"], None, fixed(1)),
    ("hole width (mm)", lambda m: 1e3 * m["surface"]["hole"]["width"], None, fixed(1)),
    ("hole depth (mm)", lambda m: 1e3 * m["surface"]["hole"]["depth"], None, fixed(1)),
    ("ridge height behind the hole (mm)", lambda m: 1e3 * m["surface"]["ridge"]["height"], None, fixed(1)),
    ("ridge length (mm)", lambda m: 1e3 * m["surface"]["ridge"]["length"], None, fixed(1)),
]


def metrics_table(reps, devices):
    """The table of comparison.md, drawn here from metrics.json in the report's units: each value,
    or its mean +- sd over the replicates ("(k of N)": the event happened in k of them)."""
    lines = ["| metric | " + " | ".join(f"{d} | study {d}" for d in devices) + " |",
             "|---|" + "---:|---:|" * len(devices)]
    first = reps[0][1]
    for name, value, study_key, fmt in TABLE:
        cells = []
        for d in devices:
            vs = values(reps, d, lambda m: happened_or_value(value(m), fmt))
            mean, sd, count = mean_sd(vs)
            text = fmt(mean) if count else "never"
            if len(reps) > 1 and count:
                text += " ± " + fmt(sd)
                if count < len(reps):
                    text += f" ({count} of {len(reps)})"
            cells.append(text)
            s = first["devices"][d]["study"].get(study_key) if study_key else None
            cells.append(f"{fmt(s)} (x{mean / s:.2f})" if s and count else "-")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def happened_or_value(v, fmt):
    """An event time that did not happen as None; other values as they are."""
    return happened(v) if fmt is when else v


def orderings_figure(metrics, devices, figures, made):
    """The study's orderings (metrics.json "orderings"): one panel per metric with each device's
    value, or mean +- sd over the replicates as bars with error bars."""
    orderings = metrics.get("orderings") or []
    if not orderings:
        return
    n = len(orderings)
    cols = 4 if n > 4 else n
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.9 * rows), squeeze=False)
    wanted = ["square", "cone", "bionic"]
    count = orderings[0]["replicates"]
    for k, o in enumerate(orderings):
        ax = axes[k // cols][k % cols]
        means = [o["devices"][d]["mean"] or 0.0 for d in wanted]
        sds = [o["devices"][d]["sd"] for d in wanted]
        ax.bar(range(3), means, yerr=sds if count > 1 else None, capsize=4,
               color=[DEVICE_COLOURS[d] for d in wanted])
        ax.set_xticks(range(3), wanted, fontsize=8)
        verdict = "reproduced" if o["reproduced"] else "NOT reproduced"
        if count > 1:
            verdict += f", {o['replicates_holding']} of {count}"
        ax.set_title(f"{o['metric']}\n({o['claim']}: {verdict})", fontsize=7)
        if o["unit"]:
            ax.set_ylabel(o["unit"].replace("^2", "²"), fontsize=8)
        ax.tick_params(labelsize=7)
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "orderings.png"), dpi=130)
    plt.close(fig)
    made.append(("orderings.png", "The study's orderings, one panel per metric: each device's value"
                 + (f", mean +- one sd over {count} replicates (error bars)" if count > 1 else
                    " (one replicate: no error bars)")
                 + "; the title says whether the study's order holds on the means and in how many replicates."))


def ordering(metrics, devices, value, unit):
    """'square > cone > bionic' check for one metric."""
    wanted = [d for d in ("square", "cone", "bionic") if d in devices]
    values = [value(metrics["devices"][d]) for d in wanted]
    ok = all(values[k] > values[k + 1] for k in range(len(values) - 1))
    text = ", ".join(f"{d} {v:.3g}{unit}" for d, v in zip(wanted, values))
    return ok, text


def ordering_line(o):
    """One of metrics.json's "orderings" as a sentence of the report."""
    n = o["replicates"]
    unit = o["unit"].replace("^2", "²")
    parts = []
    for d in ("square", "cone", "bionic"):
        s = o["devices"][d]
        if s["mean"] is None:
            parts.append(f"{d} never")
            continue
        # Three significant digits of the mean, and the sd to the same decimals.
        digits = max(0, 2 - math.floor(math.log10(abs(s["mean"])))) if s["mean"] else 0
        text = f"{d} {s['mean']:.{digits}f}" + (f" ± {s['sd']:.{digits}f}" if n > 1 else "")
        parts.append(text + (f" {unit}" if unit else ""))
    verdict = "**reproduced**" if o["reproduced"] else "**NOT reproduced**"
    if n > 1:
        verdict += f" on the means, in {o['replicates_holding']} of {n} replicates"
        if o["reproduced"]:
            verdict += ("; the means are apart by more than their sds" if o["separated"] else
                        "; the means are within their sds")
    return f"{o['metric']} (study: {o['claim']}; {o['study']}): {verdict} ({', '.join(parts)})"


def same_or_each(values, devices, spec):
    """One value when every device's pass used the same (the usual case), else one per device:
    a folder can hold devices run at different times with different --set overrides."""
    texts = {d: format(values[d], spec) for d in devices}
    if len(set(texts.values())) == 1:
        return texts[devices[0]]
    return "; ".join(f"{d}: {texts[d]}" for d in devices)


def names(items):
    """'a', 'a and b', 'a, b and c'."""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def passes(items):
    return "pass" if len(items) == 1 else "passes"


def caveats(folder, metrics, devices, setups):
    """What limits the comparison with the study, from this folder's data: every sentence is built
    from the numbers of these passes, so it stays true when the scene or the settings change."""
    s = setups[devices[0]]
    lines = []

    def each(key, scale, spec):
        return same_or_each({d: scale * setups[d][key] for d in devices}, devices, spec)

    # Particle size.
    ratio = s["radius"] / STUDY_RADIUS
    text = (f"- **Particle size.** The bed has {s['particles']} particles of mean radius "
            f"{each('radius', 1e3, '.2f')} mm "
            f"({1e3 * s['radius_min']:.2f} to {1e3 * s['radius_max']:.2f} mm); the study's have a "
            f"{1e3 * STUDY_RADIUS:.0f} mm nominal radius.")
    if abs(ratio - 1.0) > 0.05:
        text += (f" They are {ratio:.2g} times {'larger' if ratio > 1 else 'smaller'} than the study's, so "
                 f"{ratio ** 3:.2g} times {'fewer' if ratio > 1 else 'more'} particles fill the same volume: counts "
                 "(displaced particles, layer mixing) and particle-scale lengths (ridge, hole edges) do not "
                 "compare one to one.")
    lines.append(text)
    # Bed size.
    study_l, study_w, study_d = STUDY_BIN
    depth = metrics["bed"]["surface"]
    text = (f"- **Bed size.** The bed spans {1e3 * s['bed_length']:.0f} x {1e3 * s['bed_width']:.0f} mm "
            f"(particle extent) and is {1e3 * depth:.0f} mm deep; the study's bin is {1e3 * study_l:.0f} x "
            f"{1e3 * study_w:.0f} x {1e3 * study_d:.0f} mm.")
    if s["bed_length"] < 0.95 * study_l or s["bed_width"] < 0.95 * study_w:
        text += (f" It is a strip of {100 * s['bed_length'] * s['bed_width'] / (study_l * study_w):.0f} % of the "
                 f"study's area; the nearest side wall is {1e3 * s['side_gap']:.0f} mm from the hole centre "
                 f"(the study's: {1e3 * study_w / 2:.0f} mm), so the walls may confine the soil's flow.")
    if abs(depth - study_d) > 0.05 * study_d:
        text += f" The bed is {'shallower' if depth < study_d else 'deeper'} than the study's."
    lines.append(text)
    # The bin's floor and walls: a zone that reaches them is confined by the bin.
    reached = []
    reps = replicates(folder, metrics)
    for d in devices:
        for what, path in (("disturbed zone", ("disturbance", "reaches")), ("hole", ("surface", "hole", "reaches"))):
            where = {}
            for k, (_, m) in enumerate(reps):
                node = m["devices"][d]
                for key in path:
                    node = node.get(key, {}) if isinstance(node, dict) else {}
                for w in node or []:
                    where.setdefault(w, []).append(k + 1)
            for w, ks in where.items():
                at = "" if len(reps) == 1 else f" (replicate{'s' if len(ks) > 1 else ''} {', '.join(map(str, ks))})"
                reached.append(f"the {what} of {d} reaches the {w}{at}")
    if reached:
        lines.append("- **Bin boundaries.** " + "; ".join(reached).capitalize() + ". There the bin confines the "
                     "soil, so those measures are the bin's as much as the device's: a larger or deeper bin "
                     "(`bin:` in the experiment) tells how much.")
    creep = metrics["bed"].get("creep")
    if creep:
        text = (f"- **Creep.** Without any tool (the blank pass) the bed moves by a median "
                f"{1e3 * creep['median']:.2f} mm during a pass (90th percentile {1e3 * creep['p90']:.2f} mm); "
                f"{100 * creep['fraction_over_threshold']:.1f} % of its particles move more than the disturbance "
                "threshold.")
        if creep["fraction_over_threshold"] > 0.01:
            text += (" The bed is not at rest, so the disturbed zone, its areas and the layer mixing count that "
                     "creep as well as the device's work; the force, the jaw and the hole are the device's.")
        lines.append(text)
    if "bulk_density" in metrics["bed"] and "study_field_density" in metrics["bed"]:
        lines.append(f"- **Density.** The settled bed's bulk density is {metrics['bed']['bulk_density']:.0f} "
                     f"kg/m³ (solid fraction {metrics['bed']['solid_fraction']:.3f}); the study's field soil: "
                     f"{metrics['bed']['study_field_density']:.0f} kg/m³.")
    # Replicates: one bed and one pass per device unless metrics.json counts more.
    info = metrics.get("replicates", {})
    count = int(info.get("count", 1))
    bed_seeds = info.get("bed_seeds", [])
    if count > 1:
        text = (f"- **Replicates.** {count} beds (seeds {', '.join(map(str, bed_seeds))}), each passed once by every "
                "device; the tables give mean ± sd over them. The scatter between beds is the only one "
                "measured: the seeder's assumed parameters (below) are fixed.")
    else:
        text = ("- **Replicates.** One pass per device, all from the same bed"
                + (f" (bed seed {bed_seeds[0]})" if bed_seeds else "") + ". The run-to-run scatter is not "
                "measured, so a difference between devices cannot be told from noise: the ordering checks above "
                "are single comparisons (`--replicates N` measures it).")
    lines.append(text)
    # The seeder: none of these numbers is the study's.
    models = {setups[d].get("jaw_model", "plate") for d in devices}
    jaw_words = {"trailing half": "the punch's own +x (trailing) half, hinged to the fixed half at the root "
                                  "(the study's duckbill)",
                 "leading half": "the punch's own −x (leading) half, hinged to the fixed half at the root "
                                 "(the study's duckbill)",
                 "lateral half": "the punch's own +y half, cut across the travel and hinged to the fixed half "
                                 "on an axis along the travel (the study's duckbill, opening sideways)",
                 "plate": "a plate with a heel hinged beside the punch (our design, not the study's)"}
    lines.append(
        "- **Seeder and jaw are assumptions.** The jaw was "
        + " or ".join(jaw_words[m] for m in sorted(models)) + ". "
        "The study gives none of these numbers; the passes used a wheel of "
        f"{each('tip_radius', 1e3, '.0f')} mm tip radius, an insertion depth of {each('depth', 1e3, '.1f')} mm, "
        f"a forward speed of {each('speed', 1.0, '.2f')} m/s and a jaw spring of {each('stiffness', 1.0, '.3g')} "
        f"N m/rad pre-tensioned to {each('pretension', 1.0, '.3g')} N m (opening limit "
        f"{each('opening_limit_deg', 1.0, '.0f')} deg). The jaw's opening, the forces and the particle speeds "
        "depend on them: check a conclusion's sensitivity with `--set`.")
    # Events that did not happen.
    never = [d for d in devices if happened(metrics["devices"][d]["jaw"]["opens"]) is None]
    if never:
        which = "any pass" if len(never) == len(devices) else f"the {passes(never)} of {names(never)}"
        lines.append(f"- **Jaw.** The jaw never opened in {which}: the spring held it shut against the soil, and "
                     "the speeds \"at jaw opening\" of those devices are at the tip's lowest point "
                     f"({when(metrics['devices'][never[0]]['events']['tip_lowest'])} s) instead.")
    still_open = [d for d in devices if d not in never and happened(metrics["devices"][d]["jaw"]["closes"]) is None]
    if still_open:
        lines.append(f"- **Jaw.** In the {passes(still_open)} of {names(still_open)} the jaw opened and had not "
                     f"closed again by the end of the simulation ({metrics['layout']['end_time']:.3f} s).")
    return lines


def write_report(folder, metrics, devices, made, setups):
    checks = [
        ("maximum force", " N", lambda m: m["force"]["device"]["max"]),
        ("displaced particles", "", lambda m: m["disturbance"]["displaced"]),
        ("disturbed area, side view", " mm²", lambda m: 1e6 * m["disturbance"]["side_view"]["area"]),
        ("upper + middle particles carried into the lower layer", "",
         lambda m: m["layer_mixing"]["upper_into_lower"] + m["layer_mixing"]["middle_into_lower"]),
        ("ridge height", " mm", lambda m: 1e3 * m["surface"]["ridge"]["height"]),
        ("max particle speed at the jaw opening", " m/s", lambda m: m["velocity"]["at_jaw_open"]["max_speed"]),
        ("max particle speed as the punch leaves", " m/s", lambda m: m["velocity"]["at_exit"]["max_speed"]),
    ]
    # File names only: metrics.json holds absolute paths, which would tie the report to this machine.
    lines = ["# Hole-forming comparison", "",
             f"Clod {metrics['clod_version']} ({metrics['git_revision']}), experiment "
             f"`{os.path.basename(metrics['experiment'])}`, bed `{os.path.basename(metrics['bed']['scene'])}` "
             f"with {metrics['bed']['particles']} particles (surface at {1e3 * metrics['bed']['surface']:.1f} mm). "
             f"Times are on the study's clock; the tip enters the soil at {metrics['layout']['enter_time']:.3f} s "
             f"and leaves it at {metrics['layout']['exit_time']:.3f} s.", "",
             "## Metrics beside the study's values", ""]
    reps = replicates(folder, metrics)
    lines += metrics_table(reps, devices)
    lines += ["", "Units: mm, mm², N, m/s, s. \"never\": the event did not happen during the pass. "
              "(xR): Clod's value is R times the study's.", "",
              "## The study's ordering (square > cone > bionic)", ""]
    if metrics.get("orderings"):
        for o in metrics["orderings"]:
            lines.append("- " + ordering_line(o))
    elif all(d in devices for d in ("square", "cone", "bionic")):
        for name, unit, value in checks:
            ok, text = ordering(metrics, devices, value, unit)
            lines.append(f"- {name}: {'reproduced' if ok else 'NOT reproduced'} ({text})")
    else:
        lines.append("- needs all three devices (run with --device all)")
    lines += ["", "## Sensitivity to the unknowns", ""]
    if metrics.get("sensitivity"):
        lines.append("From `sensitivity/sensitivity.md` (`clod holeform ... --sensitivity`): a two-level design over "
                     "the set-up's parameters that the study does not give, one comparison per point.")
        lines.append("")
        for v in metrics["sensitivity"]:
            lines.append(f"- {v['metric']} ({v['claim']}): {v['verdict']}")
    else:
        lines.append("Not run for this folder: `clod holeform EXPERIMENT --out DIR --sensitivity` runs the devices over "
                     "a design of the unknowns (insertion depth, tip radius, forward speed, slip, jaw pre-tension) "
                     "and says which orderings survive them.")
    lines += ["", "## Caveats", ""] + caveats(folder, metrics, devices, setups)
    lines += ["", "## Figures", ""]
    for name, caption in made:
        lines += [f"![{caption}](figures/{name})", "", f"*{caption}*", ""]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(folder, "report.md"), "w", encoding="utf-8") as f:
        f.write(text)
    body = markdown.markdown(text, extensions=["tables"], output_format="html")
    with open(os.path.join(folder, "report.html"), "w", encoding="utf-8") as f:
        f.write("<!doctype html><html><head><meta charset='utf-8'><title>Clod hole-forming report</title>"
                "<style>body{font-family:sans-serif;max-width:1000px;margin:auto}img{max-width:100%}"
                "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px}"
                "</style></head><body>\n" + body + "\n</body></html>\n")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_holeform.py DIR")
    main(sys.argv[1])
