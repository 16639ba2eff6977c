#!/usr/bin/env python3
"""bench/gpu/run_device_check_asfor.sh's results (OUT folder) as one JSON: the dense settle and a batch of
thesis percolation beds with the step's monitors as parallel_reduce (asfor=0) and as parallel_for with
threshold atomics (asfor=1), run alternately in one call on one card.
    python3 bench/gpu/collect_asfor.py OUT [note] > bench/results/gpu_reductions_as_for_<card>_<date>.json"""
import json, os, subprocess, sys, tarfile, tempfile

out = sys.argv[1]
gpu = open(os.path.join(out, "t", "gpu.txt")).read().strip()
a = os.path.join(out, "a")
runs = [json.loads(l) for l in open(os.path.join(a, "settle_asfor.jsonl")) if l.strip().startswith("{")]
settle = []
for n in sorted({r["n"] for r in runs}):
    by = {m: [r["particle_steps_per_s"] for r in runs if r["n"] == n and r["reductions_as_for_option"] == m] for m in (0, 1)}
    if not by[0] or not by[1]:
        continue
    best0, best1 = max(by[0]), max(by[1])
    settle.append({"n": n, "particle_steps_per_s_reduce": by[0], "particle_steps_per_s_for": by[1],
                   "speedup_best_of_each": best1 / best0,
                   "contacts_per_particle": [r["contacts_per_particle"] for r in runs if r["n"] == n],
                   "neighbor_rebuilds": [r["neighbor_rebuilds"] for r in runs if r["n"] == n]})
batch = {}
here = os.path.dirname(os.path.abspath(__file__))
for mode in ("false", "true"):
    tgz = os.path.join(a, f"batch_asfor_{mode}.tgz")
    if not os.path.exists(tgz):
        continue
    tmp = tempfile.mkdtemp()
    with tarfile.open(tgz) as t:
        t.extractall(tmp)
    res = subprocess.run([sys.executable, os.path.join(here, "..", "batch", "collect.py"), os.path.join(tmp, f"batch-asfor-{mode}")],
                         capture_output=True, text=True, check=True)
    batch["for" if mode == "true" else "reduce"] = json.loads(res.stdout)
copy = json.load(open(os.path.join(a, "copy_bandwidth.json"))) if os.path.exists(os.path.join(a, "copy_bandwidth.json")) else None
rc = open(os.path.join(out, "t", "rc.txt")).read().split("\n") if os.path.exists(os.path.join(out, "t", "rc.txt")) else []
doc = {"benchmark": "SimOptions::reductions_as_for (issue 9 §2, §3): the step's monitors as parallel_reduce (at most 256 "
                    "blocks in Kokkos 3.4's CUDA reductions) against parallel_for with threshold atomics, alternating in one call",
       "machine": gpu, "command": "bench/gpu/run_device_check_asfor.sh (run_device_issue9.sh asfor 64)",
       "note": sys.argv[2] if len(sys.argv) > 2 else "", "copy_bandwidth": copy, "settle_dense_fp64": settle,
       "batch_percolation_M64": batch, "test_return_codes": [l for l in rc if l]}
print(json.dumps(doc, indent=1))
