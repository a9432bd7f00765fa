#!/usr/bin/env python3
"""The soil's opening torque on each device's jaw over a pass, against the spring's pre-tension.

  /usr/bin/python3 tools/plot_jaw_torque.py runs/holeform --out jaw_torque.png [--json out.json]
      [--threshold-curve curve.png --air square=0.0026,cone=0.0018,bionic=0]

Reads every DEVICE/mechanism.csv (the jaw0_hinge.soil column: the soil wrenches' generalised
force on the hinge, opening positive) and DEVICE/metrics.json (the study clock and the
pre-tension) of a `clod holeform` folder. A jaw opens once the soil's torque exceeds the
pre-tension (plus what gravity and the wheel's turn add), so the peak of each curve while the
jaw is shut is the pre-tension below which that device opens its jaw.

With --threshold-curve, from a pass whose jaw stayed shut throughout (a pre-tension above every
peak), it also draws each device's threshold curve: the time at which the soil's torque on the
shut jaw first reaches a pre-tension P, against P. That is when a jaw held by P starts to open,
to within what gravity and the wheel's turn add (the air bounds given with --air, the
pre-tension from which each jaw stays shut without soil, mark where the curve stops meaning
anything: below its bound a jaw opens in the air).
"""
import argparse
import csv
import json
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def device_series(folder: pathlib.Path):
    metrics = json.loads((folder / "metrics.json").read_text())
    offset = float(re.search(r"\+ ([0-9.eE+-]+) s", metrics["clock"]).group(1))
    t, torque, angle = [], [], []
    with open(folder / "mechanism.csv") as f:
        for row in csv.DictReader(f):
            t.append(float(row["time"]) + offset)
            torque.append(float(row["jaw0_hinge.soil"]))
            angle.append(float(row["jaw0_hinge.position"]))
    return metrics, t, torque, angle


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", help="a clod holeform output folder")
    ap.add_argument("--out", required=True, help="PNG to write")
    ap.add_argument("--json", help="also write the per-device summary here")
    ap.add_argument("--threshold-curve", help="PNG of first-reach time against pre-tension")
    ap.add_argument("--air", default="", help="DEVICE=N m,... the air bound of each device's jaw")
    a = ap.parse_args()
    root = pathlib.Path(a.folder)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    summary = {}
    series = {}
    pretension = None
    for folder in sorted(p for p in root.iterdir() if (p / "mechanism.csv").is_file()):
        try:
            metrics, t, torque, angle = device_series(folder)
        except (KeyError, FileNotFoundError):
            continue  # a run from before the soil torque was written
        jaw = metrics["jaw"]
        pretension = jaw.get("pretension", pretension)
        summary[folder.name] = {
            "peak_soil_torque_while_shut": jaw["soil_torque"]["max_while_shut"],
            "at": jaw["soil_torque"]["time_while_shut"],
            "exceeds_pretension": jaw["soil_torque"]["exceeds_pretension"],
            "opens": jaw["opens"],
            "pretension": jaw.get("pretension"),
            "tip_lowest": metrics["events"]["tip_lowest"],
        }
        series[folder.name] = (t, torque, angle)
        top.plot(t, [1e3 * v for v in torque], label=folder.name)
        bottom.plot(t, [v * 57.29578 for v in angle], label=folder.name)
    if pretension is not None:
        top.axhline(1e3 * pretension, color="k", ls="--", lw=1, label="pre-tension")
    if summary:
        lowest = next(iter(summary.values()))["tip_lowest"]
        for ax in (top, bottom):
            ax.axvline(lowest, color="grey", ls=":", lw=1)
    top.set_ylabel("soil opening torque (mN m)")
    bottom.set_ylabel("jaw angle (deg)")
    bottom.set_xlabel("time (s, study clock; dotted: tip lowest)")
    top.legend(fontsize=8)
    top.grid(alpha=0.3)
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    if a.threshold_curve:
        air = {k: float(v) for k, v in (e.split("=") for e in a.air.split(",") if e)}
        curves = threshold_curve(series, summary, air, a.threshold_curve)
        for name, curve in curves.items():
            summary[name]["threshold_curve"] = curve
            if name in air:
                summary[name]["air_bound"] = air[name]
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


def first_reach(t, torque, angle, level, shut=1.0 / 57.29578):
    """First time the torque reaches `level` while the jaw is still shut (below 1 deg), or None."""
    for k in range(len(t)):
        if angle[k] >= shut:
            return None
        if torque[k] >= level:
            return t[k]
    return None


def threshold_curve(series, summary, air, out):
    """Per device, (pre-tension, first time the soil's torque on the shut jaw reaches it) on a
    grid up to its peak; drawn with the air bounds and the tip's lowest point."""
    fig, ax = plt.subplots(figsize=(7, 4))
    curves = {}
    peak = max(max(torque) for _, torque, _ in series.values())
    levels = [peak * k / 60 for k in range(1, 61)]
    for k, (name, (t, torque, angle)) in enumerate(series.items()):
        points = [(p, first_reach(t, torque, angle, p)) for p in levels]
        points = [(p, when) for p, when in points if when is not None]
        curves[name] = [[round(p, 6), round(when, 4)] for p, when in points]
        line, = ax.plot([1e3 * p for p, _ in points], [w for _, w in points], label=name)
        if name in air:
            ax.axvline(1e3 * air[name], color=line.get_color(), ls="--", lw=1)
    if summary:
        lowest = next(iter(summary.values()))["tip_lowest"]
        ax.axhline(lowest, color="grey", ls=":", lw=1, label="tip lowest")
    ax.set_xlabel("pre-tension (mN m); dashed: each jaw's air bound")
    ax.set_ylabel("soil torque first reaches it (s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return curves


if __name__ == "__main__":
    main()
