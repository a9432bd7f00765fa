#!/usr/bin/python3
"""Tables of docs/results/repose-at-optimum.md from the per-pile records that
tools/repose_at_optimum.sh commits (docs/results/repose-at-optimum/READING-seedN.json).

    /usr/bin/python3 tools/repose_results.py [RECORDS_DIR]

Prints Markdown: one table per reading (pile, seed, angle per direction, mean of 4, mean of 36,
wall time), then the mean and standard deviation over piles beside the study's 39.34 +- 1.71 deg
(Table 2) and its calibration target 39.37 deg.
"""
import glob
import json
import math
import os
import statistics
import sys

STUDY_MEASURED = (39.34, 1.71)  # Table 2: three piles, four directions each
STUDY_TARGET = 39.37
# Table 7's six centre points (runs 5, 7, 8, 12, 13, 29; Table 6 code 0).
STUDY_CENTRE = (40.99, 41.91, 41.88, 42.41, 41.66, 43.89)

READINGS = {
    "steel0": "soil-steel without cohesion (the study's JKR between soil particles only)",
    "steel014": "gamma = 0.14 J/m^2 on soil-plate and soil-funnel too",
    "plate014": "gamma = 0.14 J/m^2 on soil-plate, none on soil-funnel",
    "lammps": "soil-steel without cohesion, LAMMPS friction load (friction_load: lammps)",
    "rolllammps": "soil-steel without cohesion, LAMMPS load for the rolling torque only",
    "lammps-plate014": "LAMMPS friction load, gamma = 0.14 J/m^2 on soil-plate",
    "gapoff": "soil-steel without cohesion, no friction in the cohesive gap (gap_friction: false)",
    "netstick": "EDEM's rolling torque on the net JKR force, integrated as dry friction that can hold "
                "(rolling_load: net, rolling_stick: true)",
    "steel0-centre": "soil-steel without cohesion, at the centre point of the study's response-surface "
                     "design (Table 6, code 0: X2 = 0.4, X3 = 0.20, X5 = 0.4, X7 = 0.20 J/m^2)",
}


def load(folder):
    records = {}
    for path in sorted(glob.glob(os.path.join(folder, "*.json"))):
        r = json.load(open(path))
        if "reading" not in r:  # the evolution-*.json records of one pile over time
            continue
        records.setdefault(r["reading"], []).append(r)
    return records


def cone_angle(r):
    """The pile's height over its base radius, as an angle (deg): the cone of the same size."""
    d = r["directions4"]
    return math.degrees(math.atan2(d["pile_height"], d["pile_radius"]))


def fmt(x, digits=2):
    return f"{x:.{digits}f}"


def table(reading, piles):
    lines = [f"### {READINGS.get(reading, reading)} (`{reading}`)", ""]
    lines.append("| seed | dir 1 | dir 2 | dir 3 | dir 4 | mean of 4 | sd of 4 | mean of 36 | "
                 "sd of 36 | H (mm) | R (mm) | atan(H/R) | settled at (s) | stop | wall (s) | revision |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---|")
    for r in sorted(piles, key=lambda r: r["seed"]):
        a4 = r["directions4"]["angles"]
        lines.append("| " + " | ".join(
            [str(r["seed"])] + [fmt(a) for a in a4] +
            [fmt(r["directions4"]["mean_angle"]), fmt(statistics.stdev(a4)),
             *(([fmt(r["directions36"]["mean_angle"]),
                 fmt(statistics.stdev(r["directions36"]["angles"]))])
               if "mean_angle" in r["directions36"] else ["–", "–"]),
             fmt(1e3 * r["directions4"]["pile_height"], 1), fmt(1e3 * r["directions4"]["pile_radius"], 1),
             fmt(cone_angle(r)), fmt(r["end_time"], 2), str(r.get("stop_reason")), str(r["wall_seconds"]),
             f"`{r['git_revision']}`"]) + " |")
    means4 = [r["directions4"]["mean_angle"] for r in piles]
    means36 = [r["directions36"]["mean_angle"] for r in piles if "mean_angle" in r["directions36"]]
    all4 = [a for r in piles for a in r["directions4"]["angles"]]
    lines.append("")
    if len(piles) > 1:
        lines.append(
            f"Over {len(piles)} piles: **{fmt(statistics.mean(means4))} ± "
            f"{fmt(statistics.stdev(means4))}°** (mean ± sd of the piles' 4-direction means), "
            f"{fmt(statistics.mean(all4))} ± {fmt(statistics.stdev(all4))}° over all "
            f"{len(all4)} directions (the study's way of quoting Table 2), "
            + (f"{fmt(statistics.mean(means36))} ± {fmt(statistics.stdev(means36))}° in 36 directions "
               f"({len(means36)} piles), " if len(means36) > 1 else "") +
            f"cone angle atan(H/R) {fmt(statistics.mean([cone_angle(r) for r in piles]))}°. "
            + (f"Study, its six centre points (Table 7): {fmt(statistics.mean(STUDY_CENTRE))} ± "
               f"{fmt(statistics.stdev(STUDY_CENTRE))}°; difference "
               f"{fmt(statistics.mean(means4) - statistics.mean(STUDY_CENTRE))}°."
               if reading.endswith("-centre") else
               f"Study: {STUDY_MEASURED[0]} ± {STUDY_MEASURED[1]}° measured, target {STUDY_TARGET}°; "
               f"difference {fmt(statistics.mean(means4) - STUDY_TARGET)}°."))
    else:
        in36 = f"{fmt(means36[0])}° in 36" if means36 else "36 directions refused by the protractor"
        lines.append(f"One pile: {fmt(means4[0])}° in 4 directions, {in36}.")
    lines.append("")
    lines += scatter(piles)
    return lines


# The study's 30-run design (Table 7; the study calls it Box-Behnken, its rows are a central
# composite design): 2^4 factorial runs, 8 axial runs at alpha = 2, 6 centre points. A linear coefficient's standard error is sigma / sqrt(sum of its coded x^2).
CCD_SUM_X2 = 16 * 1.0 + 2 * 2.0 ** 2


def scatter(piles):
    """How much one pile's measured angle scatters, from five piles or more (issue 9, item 5)."""
    full = [r for r in piles if "mean_angle" in r["directions36"]]
    if len(full) < 5:
        return []
    between4 = statistics.stdev([r["directions4"]["mean_angle"] for r in full])
    between36 = statistics.stdev([r["directions36"]["mean_angle"] for r in full])
    within = statistics.mean([statistics.stdev(r["directions36"]["angles"]) for r in full])
    # The part of the 36-direction spread that the directions' own scatter does not explain, if
    # the directions were independent (they are not quite: neighbours share particles).
    pile = math.sqrt(max(0.0, between36 ** 2 - within ** 2 / 36))
    return [
        f"**Scatter** ({len(full)} piles, different seeds): the sd between piles is "
        f"{fmt(between4)}° for the mean of 4 directions and {fmt(between36)}° for the mean of 36. "
        f"Within a pile one direction scatters by {fmt(within)}° (mean sd over the 36), which "
        f"alone would give {fmt(within / 2)}° and {fmt(within / 6)}° for means of 4 and 36 "
        f"independent directions; what is left for the piles themselves is about {fmt(pile)}°. "
        f"In the study's 30-run central composite design (Table 7) a linear coefficient would "
        f"carry a standard error of {fmt(between4 / math.sqrt(CCD_SUM_X2))}° with one pile per "
        f"run measured in 4 directions, {fmt(between36 / math.sqrt(CCD_SUM_X2))}° in 36 "
        f"(Eq. 9: X7's coded coefficient 3.65°, X3's 0.84°).",
        "",
    ]


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "docs/results/repose-at-optimum"
    records = load(folder)
    out = []
    for reading in sorted(records, key=lambda k: list(READINGS).index(k) if k in READINGS else 9):
        out += table(reading, records[reading])
    print("\n".join(out))


if __name__ == "__main__":
    main()
