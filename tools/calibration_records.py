#!/usr/bin/env python3
"""Keep a long calibration's finished points in git, and resume it from them.

A full-scale calibration (42+ funnel runs) outlasts a working session. Its run folder is too
large to commit (each point keeps particles.csv and a checkpoint), but `clod calibrate` resumes
from much less: the inputs it checks (plan.json, calibration.yaml, base-scene.yaml), each
stage's design.csv and each point's point.json (settings, seed, status, measured angles). This
tool copies exactly those files between the run folder and a small records folder:

  tools/calibration_records.py save    runs/calibration-stick docs/results/calibration-stick/records
  tools/calibration_records.py restore docs/results/calibration-stick/records runs/calibration-stick
  tools/calibration_records.py table   docs/results/calibration-stick/records

`table` prints the finished points as a Markdown table (stage, number, factor values, status,
angle over all directions and its spread, the attempts' stop reasons and wall times).

`save` copies the records of the points that have finished (a point.json exists; a point still
running has none), so the records folder never holds a half-written point. `restore` copies
them into a run folder that may not exist yet; `clod calibrate` with that --out then skips every
restored point and runs the rest. Existing files in the destination are overwritten only by
records of the same name.
"""
import pathlib
import shutil
import sys

# Files that `clod calibrate` reads when it resumes; everything else in a point is output.
TOP_LEVEL = ("plan.json", "calibration.yaml", "base-scene.yaml")
PER_STAGE = ("design.csv",)
PER_POINT = ("point.json",)


def records(root: pathlib.Path):
    """Relative paths of the resumable records under a calibration folder."""
    for name in TOP_LEVEL:
        if (root / name).is_file():
            yield pathlib.Path(name)
    for stage in sorted(p for p in root.iterdir() if p.is_dir()):
        for name in PER_STAGE:
            if (stage / name).is_file():
                yield stage.relative_to(root) / name
        for point in sorted(p for p in stage.iterdir() if p.is_dir()):
            for name in PER_POINT:
                if (point / name).is_file():
                    yield point.relative_to(root) / name


def copy(source: pathlib.Path, destination: pathlib.Path) -> int:
    if not source.is_dir():
        sys.exit(f"calibration_records: {source} is not a folder")
    count = 0
    for rel in records(source):
        target = destination / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = target.with_name(target.name + ".tmp")
        shutil.copyfile(source / rel, tmp)
        tmp.replace(target)  # a reader never sees half a file
        count += 1
    return count


def table(root: pathlib.Path) -> str:
    import json

    rows = []
    for path in sorted(root.glob("*/point-*/point.json")):
        p = json.loads(path.read_text())
        factors = p.get("values", {})
        m = p.get("measurement") or {}
        attempts = p.get("attempts", [])
        stops = ", ".join(
            f"seed {a.get('seed')}: {a.get('stop_reason') or 'failed'} at "
            f"{(a.get('run') or {}).get('time', float('nan')):.2f} s, {a.get('wall_seconds', 0):.0f} s wall"
            for a in attempts)
        angle = f"{p['angle']:.2f}" if p.get("status") == "ok" else "–"
        spread = f"{m['spread']:.2f}" if p.get("status") == "ok" and "spread" in m else "–"
        status = p.get("status", "?") + (f" ({p.get('failure_kind')})" if p.get("failure_kind") else "")
        values = " | ".join(f"{factors[k]:.3g}" for k in sorted(factors))
        rows.append((p.get("stage", path.parts[-3]), p.get("number"), values, status, angle, spread, stops,
                     sorted(factors)))
    if not rows:
        return "no finished points"
    names = rows[0][7]
    out = ["| stage | no. | " + " | ".join(names) + " | status | angle (deg) | spread (deg) | attempts |",
           "|---|---:|" + "---:|" * len(names) + "---|---:|---:|---|"]
    for r in rows:
        out.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {r[5]} | {r[6]} |")
    return "\n".join(out)


def main(argv):
    if len(argv) == 3 and argv[1] == "table":
        print(table(pathlib.Path(argv[2])))
        return
    if len(argv) != 4 or argv[1] not in ("save", "restore"):
        sys.exit(__doc__)
    count = copy(pathlib.Path(argv[2]), pathlib.Path(argv[3]))
    points = sum(1 for _ in pathlib.Path(argv[3]).glob("*/point-*/point.json"))
    print(f"{argv[1]}: {count} records copied to {argv[3]} ({points} finished points there)")


if __name__ == "__main__":
    main(sys.argv)
