#!/usr/bin/python3
"""Tile a settled, laterally periodic Clod bed rx x ry times in x and y.

Reads a Clod particles.csv (one row per particle per output time), keeps the rows
of the LAST output time only, wraps x and y into the primary periodic cell
[xlo, xlo+Lx) x [ylo, ylo+Ly) first (as ../shared/peers/common/tile.py does), then
writes rx*ry copies shifted by multiples of Lx, Ly. Ids are renumbered from 0 in
the order copy-by-copy (x copies outer, y copies inner, like tile.py), particles in
the order of the input rows. Velocities, angular velocities, radius, material and
tag are kept; time and forces are written as 0 (contact history is not carried
over: the benchmark runs warm-up steps first).

usage: tile_clod_csv.py particles.csv Lx Ly rx ry out.csv [--origin XLO YLO]
Prints the tiled box extents and the matching `--set domain.max=...` hint
(z extent taken from --zmax, default: not printed).
"""
import argparse
import csv
import math
import sys

COLS = ["time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz",
        "fx", "fy", "fz", "radius", "material", "tag"]


def last_frame(path):
    """Rows (dicts) of the last output time in a Clod particles.csv."""
    rows, t_last = [], None
    with open(path, newline="") as f:
        rd = csv.DictReader(f)
        miss = [c for c in COLS if c not in (rd.fieldnames or [])]
        if miss:
            sys.exit("%s: missing columns %s" % (path, ",".join(miss)))
        for r in rd:
            t = float(r["time"])
            if t_last is None or t > t_last:
                t_last, rows = t, []
            if t == t_last:
                rows.append(r)
    if not rows:
        sys.exit("%s: no particle rows" % path)
    return t_last, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv")
    ap.add_argument("Lx", type=float)
    ap.add_argument("Ly", type=float)
    ap.add_argument("rx", type=int)
    ap.add_argument("ry", type=int)
    ap.add_argument("out")
    ap.add_argument("--origin", nargs=2, type=float, default=(0.0, 0.0), metavar=("XLO", "YLO"))
    ap.add_argument("--zmax", type=float, default=None, help="box top, only for the printed hint")
    a = ap.parse_args()
    if a.rx < 1 or a.ry < 1 or a.Lx <= 0 or a.Ly <= 0:
        sys.exit("need Lx, Ly > 0 and rx, ry >= 1")
    t, rows = last_frame(a.csv)
    xlo, ylo = a.origin
    # wrap into the primary cell; the guard keeps x == xlo+Lx (a rounding of % ) out
    px = [(float(r["x"]) - xlo) % a.Lx for r in rows]
    py = [(float(r["y"]) - ylo) % a.Ly for r in rows]
    px = [0.0 if v >= a.Lx else v for v in px]
    py = [0.0 if v >= a.Ly else v for v in py]
    keep = ["z", "vx", "vy", "vz", "wx", "wy", "wz"]
    n = 0
    with open(a.out, "w") as f:
        f.write(",".join(COLS) + "\n")
        for i in range(a.rx):
            for j in range(a.ry):
                for k, r in enumerate(rows):
                    x = xlo + px[k] + i * a.Lx
                    y = ylo + py[k] + j * a.Ly
                    f.write("0,%d,%.9g,%.9g,%s,0,0,0,%s,%s,%s\n" % (
                        n, x, y, ",".join(r[c] for c in keep), r["radius"], r["material"], r["tag"]))
                    n += 1
    X, Y = a.rx * a.Lx, a.ry * a.Ly
    print("wrote %s: N=%d (%d x %d copies of %d particles at t=%g) box x [%.9g, %.9g] y [%.9g, %.9g]"
          % (a.out, n, a.rx, a.ry, len(rows), t, xlo, xlo + X, ylo, ylo + Y))
    if a.zmax is not None:
        print("set: --set domain.max=[%.9g,%.9g,%.9g]" % (xlo + X, ylo + Y, a.zmax))


if __name__ == "__main__":
    main()
