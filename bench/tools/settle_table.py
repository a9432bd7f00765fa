#!/usr/bin/python3
"""Markdown table of the `settle` benchmark: Clod, LIGGGHTS and LAMMPS side by side.

Reads, in the work folder of bench/run_settle.sh (default bench/work/settle):
  peers: log.bench.<lig|lmp>.<N>.np<ranks>  (the last "Loop time" = the timed run; the last
         thermo line's 6th column = compute contact/atom averaged) and
         mem.<code>.<N>.np<ranks>.r<rank>.txt (/usr/bin/time -v; RSS summed over ranks);
  Clod:  clod_bench_clod.<N>.np<threads>/run.json (timing.timed_steps, timing.timed_seconds,
         final.contacts_per_particle) and mem.clod.<N>.np<threads>.r0.txt.
particle-steps/s = N * timed steps / timed wall seconds; bytes/particle = peak RSS / N (whole
process, so it includes the executable's fixed footprint). The ratio columns give, for each
Clod row, Clod/peer particle-steps/s and Clod/peer peak RSS at the same N and core count.

usage: settle_table.py [WORKDIR]
"""
import glob
import json
import math
import os
import re
import sys

ORDER = {"clod": 0, "lig": 1, "lmp": 2}


def peak_rss_mib(work, code, n, np_):
    files = glob.glob(os.path.join(work, "mem.%s.%s.np%s.r*.txt" % (code, n, np_)))
    tot = 0.0
    for mf in files:
        m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(mf).read())
        if m:
            tot += int(m.group(1)) / 1024.0
    return tot if files else float("nan")


def peer_name(code, txt):
    first = txt.splitlines()[0] if txt else ""
    m = re.search(r"LIGGGHTS-PUBLIC ([\d.]+)", first)
    if m:
        return "LIGGGHTS " + m.group(1)
    m = re.search(r"LAMMPS \((\d+) (\w+) (\d+)", first)
    if m:
        return "LAMMPS %s%s%s" % m.groups()
    return {"lig": "LIGGGHTS", "lmp": "LAMMPS"}[code]


def peer_rows(work):
    rows = []
    for log in sorted(glob.glob(os.path.join(work, "log.bench.*"))):
        m = re.match(r"log\.bench\.(lig|lmp)\.(\d+)\.np(\d+)$", os.path.basename(log))
        if not m:
            continue
        code, n, np_ = m.groups()
        txt = open(log).read()
        loops = re.findall(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", txt)
        if len(loops) < 2:
            continue
        t, p, s, atoms = loops[-1]
        th = [l.split() for l in txt.splitlines() if re.match(r"^\s*\d+\s+\d+\s+[-\d.eE+]+\s", l)]
        cn = float(th[-1][5]) if th else float("nan")
        rows.append(dict(code=code, name=peer_name(code, txt), n=int(atoms), cores=int(p), steps=int(s),
                         wall=float(t), cn=cn, mem=peak_rss_mib(work, code, n, np_)))
    return rows


def clod_rows(work):
    rows = []
    for rj in sorted(glob.glob(os.path.join(work, "clod_bench_clod.*.np*", "run.json"))):
        m = re.match(r"clod_bench_clod\.(\d+)\.np(\d+)$", os.path.basename(os.path.dirname(rj)))
        n_tag, np_ = m.groups()
        r = json.load(open(rj))
        if r.get("status", "finished") != "finished" or "timing" not in r:
            continue
        fin = r.get("final", {})
        get = lambda k: r[k] if k in r else fin.get(k, float("nan"))
        tm = r["timing"]
        ver = r.get("clod_version", "")
        rev = r.get("git_revision", "")
        rows.append(dict(code="clod", name=("Clod %s %s" % (ver, rev[:7])).strip(), n=int(get("particle_count")),
                         cores=int(r.get("threads", np_)), steps=int(tm["timed_steps"]),
                         wall=float(tm["timed_seconds"]), cn=float(get("contacts_per_particle")),
                         mem=peak_rss_mib(work, "clod", n_tag, np_)))
    return rows


def fmt_ratio(c, p):
    if p is None:
        return "–"
    sp = c["ps"] / p["ps"]
    me = c["mem"] / p["mem"] if p["mem"] > 0 else float("nan")
    return "%.2f×, %.2f×" % (sp, me)


def main():
    work = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                             "..", "work", "settle")
    rows = peer_rows(work) + clod_rows(work)
    for r in rows:
        r["ps"] = r["n"] * r["steps"] / r["wall"] if r["wall"] > 0 else float("nan")
        r["bpp"] = r["mem"] * 1024 * 1024 / r["n"] if r["n"] else float("nan")
    rows.sort(key=lambda r: (r["n"], r["cores"], ORDER[r["code"]]))
    peer = {(r["code"], r["n"], r["cores"]): r for r in rows if r["code"] != "clod"}
    print("| code | N | threads/ranks | steps | wall s | particle-steps/s | contacts/particle "
          "| peak RSS MiB | bytes/particle | Clod/LIGGGHTS (speed, memory) | Clod/LAMMPS (speed, memory) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        if r["code"] == "clod":
            rl = fmt_ratio(r, peer.get(("lig", r["n"], r["cores"])))
            rm = fmt_ratio(r, peer.get(("lmp", r["n"], r["cores"])))
        else:
            rl = rm = "–"
        mem = "%.0f" % r["mem"] if not math.isnan(r["mem"]) else "?"
        bpp = "%.0f" % r["bpp"] if not math.isnan(r["bpp"]) else "?"
        print("| %s | %s | %d | %d | %.2f | %.3g | %.2f | %s | %s | %s | %s |"
              % (r["name"], format(r["n"], ","), r["cores"], r["steps"], r["wall"], r["ps"], r["cn"],
                 mem, bpp, rl, rm))


if __name__ == "__main__":
    main()
