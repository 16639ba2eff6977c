#!/usr/bin/env python3
"""Collects the chapter-3 batches run on a GPU (bench/gpu/run_device_chapter3.sh) into one JSON block (issue 3):
Bridgwater S1-S5 (Table 3-3, three seeds each: mean, spread) and the Figure 3-10 series at d/D = 0.085.

  bench/percolation/collect_chapter3_gpu.py DATA_DIR MACHINE > block.json

DATA_DIR holds BATCH/case_NNNN/summary.json (or error.json for a scene its batch took out) and BATCH.log."""
import json, math, os, re, sys
from statistics import mean, stdev

data, machine = sys.argv[1], sys.argv[2]
G = 9.81
out = {"machine": machine, "data": data, "batches": {}, "bridgwater_table_3_3": {}, "fig3_10_d0.085_f10": []}
thesis_e = {"S1": 0.92, "S2": 0.88, "S3": 0.84, "S4": 0.69, "S5": 0.19}
by_case = {}
for batch in sorted(os.listdir(data)):
    bdir = os.path.join(data, batch)
    if not os.path.isdir(bdir):
        continue
    log = open(os.path.join(data, batch + ".log")).read()
    m = re.search(r"(\d+) of (\d+) scenes done in ([0-9.]+) s", log)
    rate = re.findall(r"([0-9]+) steps/s", log)
    steps = re.search(r"dt = ([0-9.e-]+) s .*?, (\d+) steps", log)
    out["batches"][batch] = {"scenes_done": int(m.group(1)), "scenes": int(m.group(2)), "wall_s": float(m.group(3)),
                             "steps": int(steps.group(2)), "dt_s": float(steps.group(1)),
                             "steps_per_s": int(rate[-1]) if rate else round(int(steps.group(2)) / float(m.group(3)))}
    for case in sorted(os.listdir(bdir)):
        cdir = os.path.join(bdir, case)
        if os.path.exists(os.path.join(cdir, "summary.json")):
            s = json.load(open(os.path.join(cdir, "summary.json")))
            row = {k: s.get(k) for k in ("scene", "vp", "er_cm2_per_s", "er_fit_r_squared", "fraction_passed", "n_jammed",
                                          "n0", "simulated_time_s", "amplitude_over_D", "frequency_hz", "vb",
                                          "size_ratio_d_over_D", "bed_top_m")}
            row["seed"] = s.get("parameters", {}).get("scene", {}).get("seed")
        else:
            e = json.load(open(os.path.join(cdir, "error.json")))
            row = {"scene": e.get("scene"), "error": e.get("error")}
        row["case"] = f"{batch}/{case}"
        by_case.setdefault(batch, []).append(row)

for batch, rows in by_case.items():
    if batch.startswith("bridgwater"):
        for r in rows:
            key = r["scene"].split("-")[1]  # bridgwater-S1-steel
            out["bridgwater_table_3_3"].setdefault(key, {"material": r["scene"].split("-")[2], "runs": []})["runs"].append(r)
    else:
        out["fig3_10_d0.085_f10"] = rows
for key, c in sorted(out["bridgwater_table_3_3"].items()):
    vp = [r["vp"] for r in c["runs"]]
    er = [r["er_cm2_per_s"] for r in c["runs"]]
    c.update({"restitution_thesis": thesis_e.get(key), "vp_mean": mean(vp), "vp_std": stdev(vp) if len(vp) > 1 else None,
              "vp_min": min(vp), "vp_max": max(vp), "er_cm2_per_s_mean": mean(er),
              "er_cm2_per_s_std": stdev(er) if len(er) > 1 else None,
              "fraction_passed_mean": mean(r["fraction_passed"] for r in c["runs"])})
vp = {k: c["vp_mean"] for k, c in out["bridgwater_table_3_3"].items()}
order_e = sorted(vp, key=lambda k: -thesis_e[k])  # restitution falling
out["bridgwater_vp_rises_as_restitution_falls"] = all(vp[a] < vp[b] for a, b in zip(order_e, order_e[1:]))
json.dump(out, sys.stdout, indent=1)
print()
