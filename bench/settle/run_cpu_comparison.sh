#!/usr/bin/env bash
# sievelab (Serial, OpenMP) against LIGGGHTS 3.8 on scene "settle", in one run on this machine.
#   bench/settle/run_cpu_comparison.sh [STEPS_10K] [STEPS_40K] > bench/results/settle_cpu.json
# Needs build/ (setup.sh) and build-openmp/ (setup.sh --backend openmp), and Debian's liggghts.
# Runs are interleaved (sievelab, LIGGGHTS, sievelab, ...) so that machine noise hits both codes alike.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
S10=${1:-30000}
S40=${2:-10000}
SER="$ROOT/build/bench/bench_settle"
OMP="$ROOT/build-openmp/bench/bench_settle"
LIG="$ROOT/bench/liggghts/run_liggghts.sh"
for f in "$SER" "$OMP" "$LIG"; do [ -x "$f" ] || { echo "missing $f" >&2; exit 2; }; done
tmp=$(mktemp -d)
export OMP_PROC_BIND=spread OMP_PLACES=threads
run() { local name="$1"; shift; echo "[bench] $name" >&2; "$@" > "$tmp/$name.json"; }
for n in 10000 40000; do
  steps=$S10; [ "$n" = 40000 ] && steps=$S40
  run "sievelab_serial_$n" "$SER" "$n" "$steps"
  run "liggghts_np1_$n" "$LIG" -n "$n" -s "$steps" -r 1 -b 256 -- -var jitter_mm 0.1
  OMP_NUM_THREADS=2 run "sievelab_openmp2_$n" "$OMP" "$n" "$steps"
  run "liggghts_np2_$n" "$LIG" -n "$n" -s "$steps" -r 2 -b 256 -- -var jitter_mm 0.1
done
# memory baselines for sievelab (same method as run_liggghts.sh: RSS(N) − RSS(256))
run sievelab_serial_256 "$SER" 256 100
OMP_NUM_THREADS=2 run sievelab_openmp2_256 "$OMP" 256 100
export BENCH_ARGS="$S10 $S40"
/usr/bin/python3 - "$tmp" <<'PY'
import json, os, sys, platform, subprocess, datetime
d = sys.argv[1]
runs = {f[:-5]: json.load(open(os.path.join(d, f))) for f in sorted(os.listdir(d)) if f.endswith(".json")}
cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")]
out = {"benchmark": "settle", "machine": f"{cpu[0]}, {len(cpu)} logical cores", "date": datetime.datetime.now().isoformat(timespec="seconds"),
       "command": "bench/settle/run_cpu_comparison.sh " + " ".join(os.environ.get("BENCH_ARGS", "").split()),
       "runs": runs, "comparison": {}}
for n in (10000, 40000):
    s1, so = runs[f"sievelab_serial_{n}"], runs[f"sievelab_openmp2_{n}"]
    l1, l2 = runs[f"liggghts_np1_{n}"], runs[f"liggghts_np2_{n}"]
    def bpp(r, base):
        return (r["max_rss_mb"] - base["max_rss_mb"]) * 1048576 / (r["n"] - base["n"])
    out["comparison"][str(n)] = {
        "steps": s1["steps"],
        "one_core": {"sievelab_serial": s1["particle_steps_per_s"], "liggghts_np1": l1["particle_steps_per_s"],
                      "ratio": s1["particle_steps_per_s"] / l1["particle_steps_per_s"]},
        "two_cores": {"sievelab_openmp2": so["particle_steps_per_s"], "liggghts_np2": l2["particle_steps_per_s"],
                       "ratio": so["particle_steps_per_s"] / l2["particle_steps_per_s"]},
        "bytes_per_particle_rss": {"sievelab_serial": bpp(s1, runs["sievelab_serial_256"]),
                                    "sievelab_openmp2": bpp(so, runs["sievelab_openmp2_256"]),
                                    "liggghts_np1": l1.get("bytes_per_particle"), "liggghts_np2": l2.get("bytes_per_particle")},
        "contacts_per_particle": {"sievelab": s1["contacts_per_particle"], "liggghts": l1.get("contacts_per_particle")},
        "final_max_z_mm": {"sievelab": s1["final_max_z_mm"], "liggghts": l1.get("final_max_z_mm")},
    }
print(json.dumps(out, indent=2))
PY
rm -rf "$tmp"
