#!/usr/bin/env python3
"""One frequency of the Table 3-2 dataset (or all), with the percolation flux Vp x fraction passed as a column.

    bench/percolation/frequency_slice.py data/percolation_table3_2/results.csv 1 OUT.csv
    bench/percolation/frequency_slice.py data/percolation_table3_2/results.csv all OUT.csv

Writes the finished cases at frequency F (Hz; `all`: every frequency) of a sweep's results.csv to OUT.csv, every column kept, plus
`vp_flux` = vp * fraction_passed. Vp (Eq. 3.6) is the bed height over the mean residence time of the fines
that passed, so it stays near 0.33 while only 0.1-2 % pass and drops to 0 where none does; the flux goes to
zero with the fraction passed (docs/results.md, "The Table 3-2 data so far"). Standard library only.
"""
import csv
import os
import sys


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    source, target = argv[1], argv[3]
    frequency = None  # all
    if argv[2] != "all":
        try:
            frequency = float(argv[2])
        except ValueError:
            sys.exit(f"frequency '{argv[2]}' is neither a number (Hz) nor 'all'")
    try:
        with open(source, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{source}: {e.strerror}")
    if not rows:
        sys.exit(f"{source}: no rows")
    column = "param.walls.floor.vibration.frequency"
    for key in (column, "status", "vp", "fraction_passed"):
        if key not in rows[0]:
            sys.exit(f"{source}: no column '{key}'")
    kept = [r for r in rows if r["status"] == "done" and (frequency is None or float(r[column]) == frequency)]
    where = "at all frequencies" if frequency is None else f"at {frequency:g} Hz"
    if not kept:
        sys.exit(f"{source}: no finished case {where}")
    for r in kept:
        r["vp_flux"] = repr(float(r["vp"]) * float(r["fraction_passed"]))
    with open(target + ".part", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(kept[0].keys()))
        w.writeheader()
        w.writerows(kept)
    os.replace(target + ".part", target)  # (no half-written table under the final name)
    print(f"{target}: {len(kept)} cases {where}")


if __name__ == "__main__":
    main(sys.argv)
