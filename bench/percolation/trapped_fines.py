#!/usr/bin/env python3
"""Where the fines that did not pass a static bed are held, from a run's last snapshot (issue 3, threshold).

    /usr/bin/python3 bench/percolation/trapped_fines.py RUNDIR [RUNDIR ...]      (needs numpy and h5py)

For each run directory: how deep the remaining fines sit in the bed (fifths of its height), how many bed
spheres and other fines each touches, and the bed's own overlaps by depth (a soft bed narrows its throats
where it is loaded most: a triangle of spheres overlapping by a fraction o of D has the throat
d/D = (2/sqrt(3))(1 - o) - 1 instead of 0.1547). Prints one JSON object per run.
"""
import glob
import json
import sys

import h5py
import numpy as np


def min_image_dist(a, b, box):
    d = a[:, None, :] - b[None, :, :]
    for k in range(2):  # periodic in x and y (the percolation beds)
        d[..., k] -= box[k] * np.round(d[..., k] / box[k])
    return np.sqrt((d ** 2).sum(-1))


def analyse(rundir):
    snap = sorted(glob.glob(f"{rundir}/snapshots/*.h5"))[-1]
    with h5py.File(snap, "r") as h:
        p = h["particles/all"]
        x = p["position/value"][0]
        r = p["radius/value"][0]
        box = p["box/edges/value"][0]
    big = r > 0.5 * r.max()
    D = 2.0 * r[big].mean()
    xb, xf, rf = x[big], x[~big], r[~big]
    top = float(xb[:, 2].max() + 0.5 * D)
    edges = np.linspace(0.0, top, 6)
    out = {"run": rundir, "snapshot": snap, "bed_spheres": int(big.sum()), "fines_left": int((~big).sum()),
           "bed_top_m": round(top, 4), "fines_left_per_fifth_of_bed_bottom_to_top": [], "bed_by_depth": []}
    if len(xf):
        out["fines_left_per_fifth_of_bed_bottom_to_top"] = np.histogram(xf[:, 2], bins=edges)[0].tolist()
        d = min_image_dist(xf, xb, box)
        out["bed_contacts_per_fine_left"] = np.bincount((d < (rf[:, None] + 0.5 * D) * 1.0001).sum(1)).tolist()
        dff = min_image_dist(xf, xf, box)
        np.fill_diagonal(dff, np.inf)
        out["fine_contacts_per_fine_left"] = np.bincount((dff < (rf[:, None] + rf[None, :]) * 1.0001).sum(1)).tolist()
    for z0, z1 in zip(edges[:-1], edges[1:]):
        sel = (xb[:, 2] >= z0) & (xb[:, 2] < z1)
        d = min_image_dist(xb[sel], xb, box)
        d[d < 1e-12] = np.inf
        ov = (D - d[d < D]) / D
        out["bed_by_depth"].append({"z_m": [round(z0, 4), round(z1, 4)], "contacts_per_sphere": round(len(ov) / max(sel.sum(), 1), 2),
                                    "mean_overlap_over_D": round(float(ov.mean()), 5) if len(ov) else 0.0,
                                    "throat_d_over_D_at_mean_overlap": round(2 / np.sqrt(3) * (1 - float(ov.mean())) - 1, 4) if len(ov) else None})
    return out


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for rd in sys.argv[1:]:
        print(json.dumps(analyse(rd)))
