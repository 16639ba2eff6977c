#!/usr/bin/env bash
# OpenMP pair forces in blocks of rows (SimOptions::pair_blocks, kokkos_kernels/pair_blocks.hpp) against the
# duplicated ScatterView, on scene "settle", interleaved in one run on this machine:
#   bench/settle/run_pair_blocks_ab.sh [REPEATS] [THREADS] > bench/results/settle_openmp_pair_blocks_DATE.json
# Needs build-openmp/ (scripts/setup.sh --backend openmp --target bench_settle).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
REPEATS=${1:-2}
THREADS=${2:-2}
OMP="$ROOT/build-openmp/bench/bench_settle"
[ -x "$OMP" ] || { echo "missing $OMP" >&2; exit 2; }
tmp=$(mktemp -d)
export OMP_PROC_BIND=spread OMP_PLACES=threads OMP_NUM_THREADS=$THREADS
for r in $(seq 1 "$REPEATS"); do
  for spec in "10000 30000" "40000 10000"; do
    set -- $spec
    for pb in 0 -1; do
      echo "[bench] N=$1 steps=$2 pairblocks=$pb repeat $r" >&2
      "$OMP" "$1" "$2" "pairblocks=$pb" > "$tmp/n${1}_pb${pb}_r${r}.json"
    done
  done
done
/usr/bin/python3 - "$tmp" "$THREADS" <<'PY'
import json, os, sys, datetime, statistics
d, threads = sys.argv[1], int(sys.argv[2])
cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")]
runs = {f[:-5]: json.load(open(os.path.join(d, f))) for f in sorted(os.listdir(d)) if f.endswith(".json")}
out = {"benchmark": "settle, OpenMP pair forces in blocks of rows against the duplicated ScatterView",
       "machine": f"{cpu[0]}, {len(cpu)} logical cores", "threads": threads,
       "date": datetime.datetime.now().isoformat(timespec="seconds"),
       "command": f"bench/settle/run_pair_blocks_ab.sh REPEATS {threads}", "runs": runs, "comparison": {}}
for n in (10000, 40000):
    def rate(pb):
        return [r["particle_steps_per_s"] for k, r in runs.items() if r["n"] == n and r["pair_blocks_option"] == pb]
    scatter, blocks = rate(0), rate(-1)
    used = [r["force_evaluations_in_blocks"] / (r["steps"] + 1) for r in runs.values()
            if r["n"] == n and r["pair_blocks_option"] == -1]
    out["comparison"][str(n)] = {
        "scatter_view_particle_steps_per_s": scatter, "blocks_particle_steps_per_s": blocks,
        "ratio_of_medians": statistics.median(blocks) / statistics.median(scatter),
        "fraction_of_force_evaluations_in_blocks": used,
        "bytes_per_particle_arrays": {"scatter_view": runs[f"n{n}_pb0_r1"]["bytes_per_particle_arrays"],
                                      "blocks": runs[f"n{n}_pb-1_r1"]["bytes_per_particle_arrays"]}}
print(json.dumps(out, indent=1))
PY
rm -rf "$tmp"
