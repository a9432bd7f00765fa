#!/usr/bin/env python3
"""The soil's opening torque on each device's jaw over a pass, against the spring's pre-tension.

  /usr/bin/python3 tools/plot_jaw_torque.py runs/holeform --out jaw_torque.png [--json out.json]

Reads every DEVICE/mechanism.csv (the jaw0_hinge.soil column: the soil wrenches' generalised
force on the hinge, opening positive) and DEVICE/metrics.json (the study clock and the
pre-tension) of a `clod holeform` folder. A jaw opens once the soil's torque exceeds the
pre-tension (plus what gravity and the wheel's turn add), so the peak of each curve while the
jaw is shut is the pre-tension below which that device opens its jaw.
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
    a = ap.parse_args()
    root = pathlib.Path(a.folder)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    summary = {}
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
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
