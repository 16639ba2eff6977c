#!/usr/bin/env python3
"""How the vibrated bed of Table 3-2 follows its floor, from the runs of bed_resonance.sh (issue 8, E unit).

    /usr/bin/python3 bench/percolation/bed_resonance.py OUTDIR [--json FILE] [--csv FILE]
                                                                   (needs numpy, scipy, h5py)

For each run E<modulus>_f<frequency> it reads the snapshots of the last 0.5 s (t = 1.0-1.5 s, the floor
vibrating since 0.70 s) and reports:
- the velocity transmissibility of the bed's top and middle: the amplitude of the mean vertical velocity of
  the spheres in that layer at the drive frequency, over the floor's velocity amplitude A*omega (1 for a
  bed that moves with its floor as a rigid block; a peak above 1 is a resonance of the bed);
- the largest bed-bed contact force during the window against the largest in the settled bed at rest
  (the last 0.15 s before the floor starts), by Hertz (DESIGN.md, Eq. 3.3: F = K d^1.5, K = 2E sqrt(R)/(3(1-s^2))) from the overlaps;
- the overlap that force would put on a fine of 0.9 mm pinched between two bed spheres (case 0047's
  size), by the same law; the sweep stops a case at 40 % of the fine's diameter.
"""
import argparse
import glob
import json
import math
import os

import h5py
import numpy as np
from scipy.spatial import cKDTree

WINDOW = (1.0, 1.5)  # s; bed_resonance.sh runs 1.5 s, the floor vibrating from 0.70 s
FINE_D = 0.0009016  # m, d/D = 0.077 (case 0047)


def hertz_k(E, poisson, r_bar):
    return 2.0 * E * math.sqrt(r_bar) / (3.0 * (1.0 - poisson ** 2))


def read(snap):
    with h5py.File(snap, "r") as h:
        p = h["particles/all"]
        return (float(p["position/time"][0]), p["id/value"][0], p["position/value"][0], p["velocity/value"][0],
                p["radius/value"][0], p["box/edges/value"][0])


def overlaps(ids, x, r, box, n_bed):
    """Overlaps of all touching pairs of bed spheres (periodic in x and y); the one sphere inserted at 0.6 s
    (the scene's "fine", id >= n_bed) is left out, its landing is not the bed's load."""
    keep = ids < n_bed
    x, r = x[keep], r[keep]
    lo = x.min(0)
    y = x - lo
    size = np.array([box[0], box[1], y[:, 2].max() + 1.0])
    y[:, :2] %= size[:2]
    tree = cKDTree(y, boxsize=size)
    pairs = tree.query_pairs(2.0 * r.max(), output_type="ndarray")
    d = y[pairs[:, 0]] - y[pairs[:, 1]]
    d[:, :2] -= size[:2] * np.round(d[:, :2] / size[:2])
    o = r[pairs[:, 0]] + r[pairs[:, 1]] - np.linalg.norm(d, axis=1)
    return o[o > 0]


def amplitude_at(t, v, omega):
    """Least-squares amplitude of v(t) at angular frequency omega (with a constant)."""
    a = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    c, *_ = np.linalg.lstsq(a, v, rcond=None)
    return float(math.hypot(c[1], c[2]))


def analyse(rundir):
    par = json.load(open(os.path.join(rundir, "summary.json")))["parameters"]
    vib = par["walls"]["floor"]["vibration"]
    A, f, vib_start = vib["amplitude"], float(vib["frequency"]), vib["start"]
    E, poisson = par["materials"]["glass"]["youngs_modulus"], par["materials"]["glass"]["poisson"]
    n_bed = par["classes"]["bed"]["count"]
    snaps = sorted(glob.glob(os.path.join(rundir, "snapshots", "*.h5")))
    frames = [read(p) for p in snaps]
    rest = [fr for fr in frames if vib_start - 0.15 <= fr[0] < vib_start]
    win = [fr for fr in frames if WINDOW[0] <= fr[0] <= WINDOW[1]]
    omega = 2.0 * math.pi * f
    # layers by height in the first window frame, followed by particle id
    _, ids0, x0, _, r0, _ = win[0]
    bed_top = x0[:, 2].max()
    layers = {"top": x0[:, 2] > bed_top - 2 * 2 * r0.max(),
              "middle": np.abs(x0[:, 2] - 0.5 * bed_top) < 2 * r0.max()}
    t = np.array([fr[0] for fr in win]) - vib_start
    out = {"run": rundir, "E_Pa": E, "f_Hz": f, "bed_top_m": round(float(bed_top), 4), "frames_in_window": len(win)}
    out["amplitude_m"] = A
    out["peak_acceleration_g"] = round(A * omega ** 2 / 9.81, 3)
    for name, mask in layers.items():
        sel = ids0[mask]
        vz = [v[np.isin(ids, sel), 2].mean() for _, ids, _, v, _, _ in win]
        out[f"transmissibility_{name}"] = round(amplitude_at(t, np.array(vz), omega) / (A * omega), 3)
    R = r0.max()
    k_bed = hertz_k(E, poisson, R / 2.0)
    # contact forces over all frames of each period: the largest, and the 99.9th percentile
    f_rest_all = k_bed * np.concatenate([overlaps(fr[1], fr[2], fr[4], fr[5], n_bed) for fr in rest]) ** 1.5
    f_dyn_all = k_bed * np.concatenate([overlaps(fr[1], fr[2], fr[4], fr[5], n_bed) for fr in win]) ** 1.5
    f_rest, f_dyn = float(f_rest_all.max()), float(f_dyn_all.max())
    out["bed_force_at_rest_N"] = {"max": round(f_rest, 3), "p99.9": round(float(np.percentile(f_rest_all, 99.9)), 3),
                                  "mean": round(float(f_rest_all.mean()), 4)}
    out["bed_force_vibrated_N"] = {"max": round(f_dyn, 3), "p99.9": round(float(np.percentile(f_dyn_all, 99.9)), 3),
                                   "mean": round(float(f_dyn_all.mean()), 4)}
    out["max_force_amplification"] = round(f_dyn / f_rest, 2)
    r_fine = FINE_D / 2.0
    k_fine = hertz_k(E, poisson, r_fine * R / (r_fine + R))
    out["fine_overlap_at_that_force_pct"] = round(100.0 * (f_dyn / k_fine) ** (2.0 / 3.0) / FINE_D, 1)
    out["fine_overlap_at_rest_force_pct"] = round(100.0 * (f_rest / k_fine) ** (2.0 / 3.0) / FINE_D, 1)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--json", help="all rows, as a JSON list")
    ap.add_argument("--csv", help="E, f and the transmissibilities, for `sievelab plot vp-vb --group E`")
    a = ap.parse_args()
    runs = sorted(glob.glob(os.path.join(a.outdir, "E*_f*")), key=lambda p: (p.split("_f")[0], float(p.split("_f")[1])))
    rows = [analyse(r) for r in runs if os.path.exists(os.path.join(r, "summary.json"))]
    for row in rows:
        print(json.dumps(row))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    if a.csv:
        with open(a.csv, "w") as fh:
            fh.write("E,f_Hz,transmissibility_top,transmissibility_middle\n")
            for r in rows:
                fh.write(f"{r['E_Pa']:.0e} Pa,{r['f_Hz']},{r['transmissibility_top']},{r['transmissibility_middle']}\n")


if __name__ == "__main__":
    main()
