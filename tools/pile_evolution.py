#!/usr/bin/python3
"""How a pile evolves: per frame of a run's particles.csv, the angle of repose (clod repose),
the kinetic energy per particle, the median and 99th-percentile speed of the particles on the
plate, and how far they moved since the previous frame (median and 99th percentile). A pile at
rest has displacements far below speed x frame interval (it vibrates); a creeping pile has them
near it (it flows).

  /usr/bin/python3 tools/pile_evolution.py RUN_DIR [--clod build/clod] [--directions 36]
      [--below 0.1] [--json OUT.json] [--plot OUT.png]
  /usr/bin/python3 tools/pile_evolution.py --from-json OUT.json --plot OUT.png
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np


def frames(path):
    """(time, header, rows) per frame, rows as text lines, in file order."""
    with open(path) as f:
        header = f.readline()
        current, rows = None, []
        for line in f:
            t = line.split(",", 1)[0]
            if t != current:
                if rows:
                    yield float(current), header, rows
                current, rows = t, []
            rows.append(line)
        if rows:
            yield float(current), header, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", nargs="?")
    ap.add_argument("--clod", default="build/clod")
    ap.add_argument("--directions", type=int, default=36)
    ap.add_argument("--below", type=float, default=0.1,
                    help="particles below this height [m] count as the pile")
    ap.add_argument("--json", help="write the table as JSON here")
    ap.add_argument("--plot", help="write a PNG of angle, height and creep against time here")
    ap.add_argument("--from-json", help="plot a table written earlier (its 'frames' or itself)")
    a = ap.parse_args()
    if a.from_json:
        with open(a.from_json) as f:
            loaded = json.load(f)
        plot(loaded["frames"] if isinstance(loaded, dict) else loaded, a.plot)
        return 0

    table, previous = [], None
    for t, header, rows in frames(os.path.join(a.run, "particles.csv")):
        data = np.genfromtxt(rows, delimiter=",", usecols=(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 14))
        data = data.reshape(-1, 11)
        ids, x, v, w, r = data[:, 0].astype(int), data[:, 1:4], data[:, 4:7], data[:, 7:10], data[:, 10]
        pile = x[:, 2] < a.below
        speed = np.linalg.norm(v, axis=1)
        mass = 2600.0 * 4.0 / 3.0 * np.pi * r**3  # only for the energy scale printed
        energy = 0.5 * mass * speed**2 + 0.2 * mass * r**2 * np.linalg.norm(w, axis=1)**2
        row = {"time": t, "particles": int(len(ids)), "on_plate": int(pile.sum()),
               "kinetic_energy_per_particle": float(energy.mean()),
               "speed_median": float(np.median(speed[pile])) if pile.any() else None,
               "speed_p99": float(np.percentile(speed[pile], 99)) if pile.any() else None}
        if previous is not None and pile.any():
            before = dict(zip(previous[0], previous[1]))
            moved = [np.linalg.norm(x[k] - before[i]) for k, i in enumerate(ids)
                     if pile[k] and i in before]
            if moved:
                row["moved_median"] = float(np.median(moved))
                row["moved_p99"] = float(np.percentile(moved, 99))
        if pile.sum() > 100:
            with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as tmp:
                tmp.write(header)
                # Only the pile: particles still in the funnel or falling are not part of it.
                tmp.writelines(row_text for row_text, on in zip(rows, pile) if on)
            out = subprocess.run([a.clod, "repose", tmp.name, "--json", "--directions",
                                  str(a.directions)], capture_output=True, text=True)
            os.unlink(tmp.name)
            if out.returncode == 0:
                m = json.loads(out.stdout)
                row["angle"] = m["mean_angle"]
                row["pile_height"] = m["pile_height"]
                row["pile_radius"] = m["pile_radius"]
        table.append(row)
        previous = (ids, x)
        fmt = lambda k, s=1.0, f="%8.3f": (f % (row[k] * s)) if row.get(k) is not None else " " * 8
        print("%6.2f s %6d %s deg  h %s mm  R %s mm  KE %9.2e J  v50 %s v99 %s mm/s  "
              "moved50 %s moved99 %s mm" % (
                  t, row["on_plate"], fmt("angle", f="%6.2f"), fmt("pile_height", 1e3, "%5.1f"),
                  fmt("pile_radius", 1e3, "%5.1f"), row["kinetic_energy_per_particle"],
                  fmt("speed_median", 1e3, "%6.2f"), fmt("speed_p99", 1e3, "%6.2f"),
                  fmt("moved_median", 1e3, "%6.3f"), fmt("moved_p99", 1e3, "%6.3f")),
              flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(table, f, indent=1)
    if a.plot:
        plot(table, a.plot)


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(11, 3.2))
    t = [r["time"] for r in table if r.get("angle") is not None]
    ax[0].plot(t, [r["angle"] for r in table if r.get("angle") is not None], "o-")
    ax[0].set(xlabel="time (s)", ylabel="angle of repose (deg)", title="angle (flank fit)")
    t = [r["time"] for r in table if r.get("pile_height") is not None]
    ax[1].plot(t, [1e3 * r["pile_height"] for r in table if r.get("pile_height") is not None],
               "o-", label="height")
    ax[1].plot(t, [1e3 * r["pile_radius"] for r in table if r.get("pile_radius") is not None],
               "s-", label="radius")
    ax[1].set(xlabel="time (s)", ylabel="mm", title="pile height and radius")
    ax[1].legend()
    rows = [r for r in table if r.get("moved_median") is not None]
    step = [b["time"] - a["time"] for a, b in zip(table, table[1:])]
    dt = min(step) if step else 1.0
    ax[2].semilogy([r["time"] for r in rows], [1e3 * r["moved_median"] / dt for r in rows], "o-",
                   label="median displacement / frame interval")
    ax[2].semilogy([r["time"] for r in rows], [1e3 * r["speed_median"] for r in rows], "s-",
                   label="median speed")
    ax[2].set(xlabel="time (s)", ylabel="mm/s", title="motion of the pile")
    ax[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=80)


if __name__ == "__main__":
    sys.exit(main())
