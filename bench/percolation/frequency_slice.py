#!/usr/bin/env python3
"""One frequency of the Table 3-2 dataset (or all), with the percolation flux Vp x fraction passed as a column.

    bench/percolation/frequency_slice.py data/percolation_table3_2/results.csv 1 OUT.csv
    bench/percolation/frequency_slice.py data/percolation_table3_2/results.csv all OUT.csv
    bench/percolation/frequency_slice.py data/percolation_table3_2/results.csv all OUT.csv \
        data/percolation_spontaneous/results.csv

Writes the finished cases at frequency F (Hz; `all`: every frequency) of a sweep's results.csv to OUT.csv, every column kept, plus
`vp_flux` = vp * fraction_passed. Vp (Eq. 3.6) is the bed height over the mean residence time of the fines
that passed, so it stays near 0.33 while only 0.1-2 % pass and drops to 0 where none does; the flux goes to
zero with the fraction passed (docs/results.md, "The Table 3-2 data so far"). A fourth argument, the
results.csv of the spontaneous sweep (percolation_spontaneous.toml, the floor at rest), adds its finished
cases with A/D = 0 and f = 0, as the thesis places spontaneous percolation (section 3.4.4). Standard
library only.
"""
import csv
import os
import sys


def read_rows(path, keys):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    if not rows:
        sys.exit(f"{path}: no rows")
    for key in keys:
        if key not in rows[0]:
            sys.exit(f"{path}: no column '{key}'")
    return rows


def main(argv):
    if len(argv) not in (4, 5):
        sys.exit(__doc__)
    source, target = argv[1], argv[3]
    frequency = None  # all
    if argv[2] != "all":
        try:
            frequency = float(argv[2])
        except ValueError:
            sys.exit(f"frequency '{argv[2]}' is neither a number (Hz) nor 'all'")
    column = "param.walls.floor.vibration.frequency"
    rows = read_rows(source, (column, "status", "vp", "fraction_passed"))
    kept = [r for r in rows if r["status"] == "done" and (frequency is None or float(r[column]) == frequency)]
    where = "at all frequencies" if frequency is None else f"at {frequency:g} Hz"
    if not kept:
        sys.exit(f"{source}: no finished case {where}")
    spontaneous = []
    if len(argv) == 5:
        rest = read_rows(argv[4], ("param.d_over_D", "status", "vp", "fraction_passed", "amplitude_over_D"))
        for r in rest:
            if r["status"] != "done":
                continue
            if float(r["amplitude_over_D"]) != 0.0:
                sys.exit(f"{argv[4]}: case {r['case_id']} has a vibrated floor (A/D = {r['amplitude_over_D']})")
            r["param.A_over_D"] = "0"
            r[column] = "0"
            spontaneous.append(r)
    kept += spontaneous
    for r in kept:
        r["vp_flux"] = repr(float(r["vp"]) * float(r["fraction_passed"]))
    fields = list(kept[0].keys())
    for r in kept:
        fields += [k for k in r if k not in fields]
    with open(target + ".part", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, restval="")
        w.writeheader()
        w.writerows(kept)
    os.replace(target + ".part", target)  # (no half-written table under the final name)
    extra = f" and {len(spontaneous)} spontaneous (A/D = 0, f = 0)" if spontaneous else ""
    print(f"{target}: {len(kept) - len(spontaneous)} cases {where}{extra}")


if __name__ == "__main__":
    main(sys.argv)
