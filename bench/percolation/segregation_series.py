#!/usr/bin/env python3
"""The segregation index of a Brazil-nut run over time, from its snapshots (the formula of
core/analyses/segregation.cpp: (h_large - h_small) / mean(h_large, h_small), heights above the lowest sphere
bottom of the two classes). Needs h5py (/usr/bin/python3 on Debian).

    bench/percolation/segregation_series.py RUNDIR LARGE_CLASS_ID SMALL_CLASS_ID"""
import glob, json, os, sys

import h5py
import numpy as np


def main():
    run, cl, cs = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    t_s, index = [], []
    for f in sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.h5"))):
        with h5py.File(f, "r") as h:
            p = h["particles/all"]
            x = p["position/value"][()]
            c = p["class_id/value"][()]
            r = p["radius/value"][()] if "radius" in p else p["diameter/value"][()] / 2
            t = float(np.ravel(p["position/time"][()])[0])
        x, c, r = x.reshape(-1, 3), c.ravel(), r.ravel()
        keep = (c == cl) | (c == cs)
        if not np.any(c == cl) or not np.any(c == cs):
            continue
        z0 = np.min(x[keep, 2] - r[keep])
        hl, hs = np.mean(x[c == cl, 2]) - z0, np.mean(x[c == cs, 2]) - z0
        t_s.append(round(t, 3))
        index.append(round(float((hl - hs) / (0.5 * (hl + hs))), 3))
    print(json.dumps({"t_s": t_s, "index": index}))


if __name__ == "__main__":
    main()
