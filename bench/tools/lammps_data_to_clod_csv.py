#!/usr/bin/python3
"""Convert a LAMMPS/LIGGGHTS data file of the `settle` case to Clod's particle CSV.

Reads either
  * the loose lattice written by ../shared/peers/common/gen_lattice.py
    (`Atoms # sphere` section: id type diameter density x y z), or
  * a tiled bed written by ../shared/peers/common/tile.py (the same Atoms section
    plus a `Velocities` section: id vx vy vz wx wy wz),
and writes Clod's particles.csv format, one row per particle, ordered by id:

  time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,radius,material,tag

with time 0, forces 0, radius = diameter / 2, material = MATERIAL (default `soil`),
tag 0, id = LAMMPS id - 1 (ids start at 0). Particles without a Velocities entry
are at rest.

It prints the box bounds on stdout, also as `--set` arguments for `clod run`:
  box: xlo xhi ylo yhi zlo zhi
  set: --set domain.min=[xlo,ylo,zlo] --set domain.max=[xhi,yhi,zhi]

usage: lammps_data_to_clod_csv.py IN.data OUT.csv [--material NAME] [--density RHO]
  --density RHO: warn when the data file's per-atom density differs from RHO
                 (the Clod scene sets the density per material, not per particle).
"""
import argparse
import math
import sys

HEADER = "time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,radius,material,tag"
SECTIONS = {"Atoms", "Velocities", "Masses", "Bonds", "Angles", "Dihedrals", "Impropers",
            "Pair Coeffs", "Ellipsoids", "Lines", "Triangles", "Bodies"}


def read_data(path):
    """Return (box, atoms, velocities): box = [(lo, hi)] * 3, atoms = {id: (type, diam, dens, x, y, z)},
    velocities = {id: (vx, vy, vz, wx, wy, wz)}."""
    with open(path) as f:
        lines = f.read().splitlines()
    box = [None, None, None]
    natoms = None
    atoms, vels = {}, {}
    section = None
    for ln in lines[1:]:                      # first line is a comment by definition
        s = ln.split("#", 1)[0].strip()
        if not s:
            continue
        head = s.split()
        if s in SECTIONS:                     # section keyword, e.g. "Atoms # sphere"
            section = s
            continue
        if section is None:                   # header
            if s.endswith(" atoms"):
                natoms = int(head[0])
            for k, ax in enumerate("xyz"):
                if s.endswith("%slo %shi" % (ax, ax)):
                    box[k] = (float(head[0]), float(head[1]))
            continue
        if section == "Atoms":
            if len(head) < 7:
                sys.exit("%s: bad Atoms line (want id type diameter density x y z): %r" % (path, ln))
            i = int(head[0])
            atoms[i] = (int(head[1]), float(head[2]), float(head[3]),
                        float(head[4]), float(head[5]), float(head[6]))
        elif section == "Velocities":
            if len(head) < 7:
                sys.exit("%s: bad Velocities line (want id vx vy vz wx wy wz): %r" % (path, ln))
            vels[int(head[0])] = tuple(float(v) for v in head[1:7])
        # other sections are ignored
    if any(b is None for b in box):
        sys.exit("%s: missing xlo/xhi, ylo/yhi or zlo/zhi line" % path)
    if natoms is not None and natoms != len(atoms):
        sys.exit("%s: header says %d atoms, Atoms section has %d" % (path, natoms, len(atoms)))
    missing = set(vels) - set(atoms)
    if missing:
        sys.exit("%s: Velocities for unknown atom ids, e.g. %d" % (path, min(missing)))
    return box, atoms, vels


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("data")
    ap.add_argument("csv")
    ap.add_argument("--material", default="soil")
    ap.add_argument("--density", type=float, default=2600.0)
    a = ap.parse_args()
    box, atoms, vels = read_data(a.data)
    dens = {round(v[2], 6) for v in atoms.values()}
    if any(not math.isclose(d, a.density, rel_tol=1e-6) for d in dens):
        print("warning: data file densities %s differ from --density %g (the Clod scene's "
              "material density is what counts)" % (sorted(dens), a.density), file=sys.stderr)
    zero = (0.0,) * 6
    with open(a.csv, "w") as f:
        f.write(HEADER + "\n")
        for new_id, i in enumerate(sorted(atoms)):
            _, d, _, x, y, z = atoms[i]
            vx, vy, vz, wx, wy, wz = vels.get(i, zero)
            f.write("0,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,0,0,0,%.9g,%s,0\n"
                    % (new_id, x, y, z, vx, vy, vz, wx, wy, wz, 0.5 * d, a.material))
    (xl, xh), (yl, yh), (zl, zh) = box
    print("wrote %s: %d particles (%d with velocities)" % (a.csv, len(atoms), len(vels)))
    print("box: %.9g %.9g %.9g %.9g %.9g %.9g" % (xl, xh, yl, yh, zl, zh))
    print("set: --set domain.min=[%.9g,%.9g,%.9g] --set domain.max=[%.9g,%.9g,%.9g]" % (xl, yl, zl, xh, yh, zh))


if __name__ == "__main__":
    main()
