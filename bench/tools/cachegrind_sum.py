#!/usr/bin/env python3
"""Sums a cachegrind output file per function and prints the largest functions' counts.

    cachegrind_sum.py FILE [TOP]

Columns: instructions (Ir), data reads and writes (Dr, Dw), first-level data misses (D1mr,
D1mw), last-level data misses (DLmr, DLmw: lines from and to memory), conditional branches and
their mispredictions by cachegrind's simple predictor (Bc, Bcm). Counts, not times: the same
binary on the same input gives the same numbers.
"""
import collections
import sys

SHOWN = ["Ir", "Dr", "Dw", "D1mr", "D1mw", "DLmr", "DLmw", "Bc", "Bcm"]


def main() -> None:
    path = sys.argv[1]
    top = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    events: list[str] = []
    function = None
    totals: dict[str, list[int]] = collections.defaultdict(list)
    with open(path) as f:
        for line in f:
            if line.startswith("events:"):
                events = line.split()[1:]
            elif line.startswith("fn="):
                function = line[3:].strip()
            elif line[:1].isdigit() and function is not None:
                # "line count count ...": trailing zero counts may be left out.
                counts = [int(x) for x in line.split()[1:]]
                counts += [0] * (len(events) - len(counts))
                sums = totals[function]
                if not sums:
                    sums.extend([0] * len(events))
                for k, c in enumerate(counts):
                    sums[k] += c
    missing = [e for e in SHOWN if e not in events]
    if missing:
        sys.exit(f"{path}: no {', '.join(missing)} counts (run cachegrind with "
                 "--branch-sim=yes --cache-sim=yes)")
    index = [events.index(e) for e in SHOWN]
    grand = [sum(v[k] for v in totals.values()) for k in range(len(events))]
    print("%-44s" % "function" + "".join("%13s" % e for e in SHOWN))
    print("%-44s" % "(all)" + "".join("%13d" % grand[k] for k in index))
    for name, sums in sorted(totals.items(), key=lambda kv: -kv[1][0])[:top]:
        print("%-44s" % name[:44] + "".join("%13d" % sums[k] for k in index))


if __name__ == "__main__":
    main()
