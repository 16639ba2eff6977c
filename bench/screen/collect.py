#!/usr/bin/env python3
"""Collects the screen runs of bench/screen/jobs_device.txt (runs/<name>/summary.json) into
bench/results/screen_trends.json (d50 against f and theta, the choking pair) and
bench/results/screen_feed1_reference.json (the full-size Feed-1 run: partition curve and per-segment
flows). Usage: bench/screen/collect.py RUNS_DIR MACHINE_DESCRIPTION"""
import json
import os
import sys

runs, machine = sys.argv[1], sys.argv[2]
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results")


def load(name):
    path = os.path.join(runs, name, "summary.json")
    if not os.path.exists(path):
        return None
    return json.load(open(path))


def brief(s):
    keys = ["state", "state_reason", "d25_mm", "d50_mm", "d75_mm", "ep_mm", "partition", "classes_mm",
            "feed_per_s", "overflow_per_s", "underflow_per_s", "holdup_trend_per_s", "holdup_window",
            "window_s", "wall_time_s", "simulated_time_s", "steps", "particle_steps_per_s", "backend", "efficiency"]
    return {k: s.get(k) for k in keys}


def series(names, values, label):
    out = []
    for n, v in zip(names, values):
        s = load(n)
        out.append({label: v, "run": n, **(brief(s) if s else {"missing": True})})
    return out


def d50_bound(p):
    """d50, or (when the partition curve starts above 50 % at the smallest class) an upper bound: the
    smallest class's diameter; None when the run is missing or the curve never reaches 50 %."""
    if p.get("d50_mm") is not None:
        return p["d50_mm"], False
    part, d = p.get("partition"), p.get("classes_mm")
    if part and d and part[0] is not None and part[0] > 0.5:
        return d[0], True
    return None, False


def falls(points):
    d = []
    for p in points:
        v, bound = d50_bound(p)
        if v is None:
            return None
        p["d50_below_smallest_class"] = bound
        d.append(v)
    return all(b < a or (pb["d50_below_smallest_class"] and b <= a) for a, b, pb in zip(d, d[1:], points[1:]))


f_points = series(["screen_f20", "screen_f30", "screen_f40", "screen_f60"], [20, 30, 40, 60], "frequency_hz")
t_points = series(["screen_t7", "screen_f30", "screen_t15", "screen_t22"], [7, 11, 15, 22], "inclination_deg")
choke = {n: (brief(load(n)) if load(n) else {"missing": True})
         for n in ["choke_A1.5_f25_t5", "choke_A2_f30_t11", "choke_full_A1.5_f25_t5"]}
trends = {
    "machine": machine,
    "scene": "scenarios/screen/single_deck_reduced.toml (200 mm deck, 30 % of Feed-1, 3 s, last 1.5 s averaged)",
    "jobs": "bench/screen/jobs_device.txt",
    "d50_against_frequency": {"A_mm": 2.0, "theta_deg": 11.0, "points": f_points,
                              "thesis_figure_4_8": "d50 falls as f grows", "d50_falls": falls(f_points)},
    "d50_against_inclination": {"A_mm": 2.0, "f_hz": 30.0, "points": t_points,
                                "thesis_figure_4_10": "d50 falls as theta grows", "d50_falls": falls(t_points)},
    "choking_figure_6_1": {"scene": "choke_*: reduced deck with the full Feed-1 rates, 4 s, last 2 s; choke_full_*: the full 600 mm deck (single_deck.toml), 5 s, last 2 s (OpenMP, 2 threads, resumed from a Serial checkpoint at 2.25 s)",
                           "thesis": "A = 1.5 mm, f = 25 Hz, theta = 5 deg chokes; A = 2 mm, f = 30 Hz, theta = 11 deg does not",
                           "runs": choke},
}
json.dump(trends, open(os.path.join(root, "screen_trends.json"), "w"), indent=2)
full = load("screen_full_feed1")
if full:
    ref = {"machine": machine, "scene": "scenarios/screen/single_deck.toml (Feed-1, A = 2 mm, f = 30 Hz, theta = 11 deg)",
           **brief(full), "segments": full.get("segments"), "mass_balance": full.get("mass_balance"),
           "residence_time_s": full.get("residence_time_s"), "n_particles_end": full.get("n_particles")}
    json.dump(ref, open(os.path.join(root, "screen_feed1_reference.json"), "w"), indent=2)
print(json.dumps({"f": [p.get("d50_mm") for p in f_points], "theta": [p.get("d50_mm") for p in t_points],
                  "choke": {k: v.get("state") for k, v in choke.items()}, "full": bool(full)}))
