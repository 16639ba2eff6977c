#!/usr/bin/env python3
"""Cases per hour from bench_percolation_batch.sh's output directory (see there): JSON on stdout."""
import glob, json, sys

dest = sys.argv[1]
times = {}
for line in open(f"{dest}/times.txt"):
    m, t, a, b = line.split()
    times[(int(m), float(t))] = (t, float(b) - float(a))
out = []
for m in sorted({k[0] for k in times}):
    (t1, (s1, w1)), (t2, (s2, w2)) = sorted(((k[1], v) for k, v in times.items() if k[0] == m))
    first = json.load(open(f"{dest}/summaries_{m}_{s2}/case_0000.json"))
    passed = [json.load(open(p))["fraction_passed"] for p in sorted(glob.glob(f"{dest}/summaries_{m}_{s2}/case_*.json"))]
    per_sim_s = (w2 - w1) / (t2 - t1)
    case = w1 + (4.0 - t1) * per_sim_s
    batch = first.get("batch", {})
    out.append({"M": m, "particles": first["n_inserted"] * m, "dt_s": first["dt_s"], "t1_s": t1, "t2_s": t2,
                "wall_s_t1": w1, "wall_s_t2": w2, "wall_s_per_simulated_s_vibrated": per_sim_s,
                "projected_wall_s_per_batch_of_4s_cases": case, "cases_per_hour": m * 3600.0 / case,
                "minutes_for_291_cases": 291.0 * case / m / 60.0,
                "batch_particle_steps_per_s_to_t2": batch.get("particle_steps_per_s", first["particle_steps_per_s"]),
                "neighbor_rebuilds_to_t2": first["neighbor_rebuilds"],
                "fraction_passed_range_at_t2": [min(passed), max(passed)], "cases_completed": len(passed)})
print(json.dumps(out, indent=2))
