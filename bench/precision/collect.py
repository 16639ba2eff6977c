#!/usr/bin/env python3
"""Speed against accuracy of mixed precision (issue 9): joins the dense-settle runs (bench_settle ... dense
[mixed], JSON lines) and the accuracy runs (bench/precision/accuracy.py) of one device call into one JSON
result and a CSV for bench/precision/plot_precision.gp.

    bench/precision/collect.py DIR CARD OUT.json OUT.csv
DIR holds settle_precision.jsonl, accuracy_cuda.json and gpu.txt (bench/gpu/run_device_precision.sh)."""
import json, os, statistics, sys


def main():
    d, card, out_json, out_csv = sys.argv[1:5]
    runs = [json.loads(l) for l in open(os.path.join(d, "settle_precision.jsonl")) if l.strip().startswith("{")]
    speed = {}
    for r in runs:
        key = (r["n"], "mixed" if r.get("precision", "FP64").startswith("mixed") else "fp64")
        speed.setdefault(key, []).append(r["particle_steps_per_s"])
    acc = json.load(open(os.path.join(d, "accuracy_cuda.json")))
    res = {"benchmark": "issue 9: mixed precision (FP32 pair-force arithmetic) against FP64 on one GPU",
           "machine": card, "gpu": open(os.path.join(d, "gpu.txt")).read().strip(),
           "command": "bench/gpu/run_device_precision.sh; bench/precision/collect.py",
           "settle_dense_particle_steps_per_s": {}, "accuracy_worst": acc["worst"],
           "accuracy_tests_passed": {"fp64": acc["fp64"]["tests_passed"], "mixed": acc["mixed"]["tests_passed"]},
           "settled_bed": {"fp64": acc["fp64"]["settled_bed"], "mixed": acc["mixed"]["settled_bed"]}}
    rows = []
    for n in sorted({k[0] for k in speed}):
        a, b = speed.get((n, "fp64"), []), speed.get((n, "mixed"), [])
        if not a or not b:
            continue
        res["settle_dense_particle_steps_per_s"][str(n)] = {"fp64": a, "mixed": b, "speedup_best": max(b) / max(a)}
        rows.append((n, max(a), max(b)))
    w = acc["worst"]
    with open(out_csv, "w") as f:
        f.write("# n, fp64 particle-steps/s, mixed particle-steps/s, energy drift fp64, mixed, impact delta_max rel. "
                "error fp64, mixed\n")
        for n, a, b in rows:
            f.write(f"{n} {a:.6g} {b:.6g} {w['fp64']['energy_drift']:.4g} {w['mixed']['energy_drift']:.4g} "
                    f"{w['fp64']['impact_delta_max_rel_error']:.4g} {w['mixed']['impact_delta_max_rel_error']:.4g}\n")
    with open(out_json, "w") as f:
        f.write(json.dumps(res, indent=1) + "\n")
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
