#!/usr/bin/env python3
"""Figure 7-10a series: packing fraction of ellipses against aspect ratio for several lambda (and the exact solver).

  collect_lambda.py GRID_DIR OUT.csv [GRID_DIR ...]   (run_packing_grid.sh outputs with --lambda cases; runs of
  ellipses, eta = 2, at mu = 0.3 only, so that a Table 7-3 grid's folder can add its lambda = 0.02 runs)

One row per run: alpha, lambda (0 for the exact solver), model, particles, packing fraction, coordination number,
settled, simulated time."""
import glob
import json
import os
import sys


def main():
    grids, out = [sys.argv[1]] + sys.argv[3:], sys.argv[2]
    rows = []
    paths = [p for g in grids for p in sorted(glob.glob(os.path.join(g, "*", "summary.json")))]
    for path in paths:
        with open(path) as f:
            s = json.load(f)
        sp = s["species"][0]
        if sp["eta"] != 2.0 or s["parameters"]["mu"] != 0.3:
            continue
        lam = s["lambda"] if s["model"] == "table" else 0.0
        rows.append((sp["eta"], sp["alpha"], lam, s["model"], s["particles"], s["packing_fraction"],
                     s["coordination_number"], int(s["settled"]), s["simulated_time_s"]))
    rows.sort()
    with open(out, "w") as f:
        f.write("eta,alpha,lambda,model,particles,packing_fraction,coordination_number,settled,simulated_time_s\n")
        for r in rows:
            f.write("%g,%g,%g,%s,%d,%.6f,%.6f,%d,%.3f\n" % r)


if __name__ == "__main__":
    main()
