#!/usr/bin/env python3
"""Scores the GPR learned from an active-learning sweep (`sievelab sweep ... --active vp`) on an independent
DEM dataset: trains `sievelab learn train` on the sweep's done cases and predicts the other dataset's done
cases with `sievelab learn predict`; prints one JSON object (RMSE, the cases run and failed, the sweep's
own estimate at its last round).
    evaluate_active_sweep.py SIEVELAB SWEEP_DIR TEST_RESULTS_CSV [target] [features,comma,separated]
"""
import csv, json, math, subprocess, sys, tempfile, os

exe, sweep_dir, test_csv = sys.argv[1:4]
target = sys.argv[4] if len(sys.argv) > 4 else "vp"
features = sys.argv[5] if len(sys.argv) > 5 else "param.A_over_D,param.walls.floor.vibration.frequency"
tmp = tempfile.mkdtemp()
model = os.path.join(tmp, "model.json")
subprocess.run([exe, "learn", "train", os.path.join(sweep_dir, "results.csv"), "--learner", "gpr_squared_exponential",
                "--features", features, "--targets", target, "--out", model], check=True, capture_output=True)
pred = subprocess.run([exe, "learn", "predict", model, test_csv], check=True, capture_output=True, text=True).stdout
predicted = [float(r[target]) for r in csv.DictReader(pred.splitlines())]
truth = [float(r[target]) for r in csv.DictReader(open(test_csv)) if r["status"] == "done"]
assert len(predicted) == len(truth), (len(predicted), len(truth))
rmse = math.sqrt(sum((p - t) ** 2 for p, t in zip(predicted, truth)) / len(truth))
rows = list(csv.DictReader(open(os.path.join(sweep_dir, "results.csv"))))
log = json.load(open(os.path.join(sweep_dir, "active.json")))
last = [r for r in log["rounds"] if "estimate" in r]
print(json.dumps({"sweep": sweep_dir, "test_set": test_csv, "test_cases": len(truth),
                  "cases_done": sum(r["status"] == "done" for r in rows),
                  "cases_failed": sum(r["status"] == "failed" for r in rows),
                  "rmse_on_test_set": rmse,
                  "sweep_estimate_last_round": last[-1]["estimate"] if last else None}, indent=1))
