#!/usr/bin/env python3
"""Collects the static full-size threshold runs (issue 3 section 3) into bench/results/percolation_chapter3.json.

    /usr/bin/python3 bench/percolation/collect_threshold_full.py RUNS_DIR BLOCK_NAME MACHINE COMMAND

RUNS_DIR holds one run directory per case (sievelab run ... --out RUNS_DIR/NAME); every directory with a
summary.json is taken. Adds, per case, the summary's results, the times by which 50 % / 90 % / all of the
passes had happened (does passing stop, or is it only slow?), and where the fines that stayed are held
(bench/percolation/trapped_fines.py).
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from trapped_fines import analyse  # noqa: E402

KEYS = ["scene", "simulated_time_s", "wall_time_s", "steps", "dt_s", "n0", "n_passed", "fraction_passed",
        "n_jammed", "vp", "vp_std", "er_cm2_per_s", "er_fit_r_squared", "released_at_s", "bed_top_m",
        "size_ratio_d_over_D", "backend", "version"]


def case(rundir):
    s = json.load(open(f"{rundir}/summary.json"))
    out = {k: s[k] for k in KEYS if k in s}
    passes = f"{rundir}/percolation_passes.csv"
    if os.path.exists(passes):
        a = np.atleast_2d(np.genfromtxt(passes, delimiter=",", skip_header=2))
        if a.size:
            t = np.sort(a[:, 2])
            out["pass_time_s"] = {"first": float(t[0]), "median": float(np.median(t)),
                                  "90_percent_of_passes": float(t[int(0.9 * (len(t) - 1))]), "last": float(t[-1])}
    if os.path.isdir(f"{rundir}/snapshots"):
        tr = analyse(rundir)
        out["fines_left"] = {k: tr[k] for k in tr if k.startswith(("fines_left", "bed_contacts", "fine_contacts"))}
        out["bed_by_depth"] = tr["bed_by_depth"]
    return out


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    runs, block, machine, command = sys.argv[1:]
    cases = {d: case(os.path.join(runs, d)) for d in sorted(os.listdir(runs))
             if os.path.exists(os.path.join(runs, d, "summary.json"))}
    path = "bench/results/percolation_chapter3.json"
    doc = json.load(open(path))
    doc[block] = {"machine": machine, "command": command, "cases": cases}
    with open(path + ".tmp", "w") as f:
        f.write(json.dumps(doc, indent=1, ensure_ascii=False) + "\n")
    os.replace(path + ".tmp", path)
    for name, c in cases.items():
        print(f"{name:16s} passed {c.get('fraction_passed')}  last pass {c.get('pass_time_s', {}).get('last')}")


if __name__ == "__main__":
    main()
