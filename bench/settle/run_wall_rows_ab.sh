#!/usr/bin/env bash
# The wall kernel over the rows near a wall (find_wall_rows, kokkos_kernels/walls.hpp) against the kernel over
# every row (SimOptions::walls_visit_every_row; the same forces), on scene "settle", Serial and OpenMP,
# interleaved in one run on this machine:
#   bench/settle/run_wall_rows_ab.sh [REPEATS] [THREADS] > bench/results/settle_wall_rows_DATE.json
# Needs build/ (scripts/setup.sh) and build-openmp/ (scripts/setup.sh --backend openmp --target bench_settle).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
REPEATS=${1:-2}
THREADS=${2:-2}
SER="$ROOT/build/bench/bench_settle"
OMP="$ROOT/build-openmp/bench/bench_settle"
for f in "$SER" "$OMP"; do [ -x "$f" ] || { echo "missing $f" >&2; exit 2; }; done
tmp=$(mktemp -d)
export OMP_PROC_BIND=spread OMP_PLACES=threads OMP_NUM_THREADS=$THREADS
for r in $(seq 1 "$REPEATS"); do
  for spec in "10000 30000" "40000 10000"; do
    set -- $spec
    for backend in serial openmp; do
      exe=$SER; [ "$backend" = openmp ] && exe=$OMP
      for mode in all near; do
        arg=""; [ "$mode" = all ] && arg="walls=all"
        echo "[bench] N=$1 steps=$2 $backend walls=$mode repeat $r" >&2
        "$exe" "$1" "$2" $arg > "$tmp/n${1}_${backend}_${mode}_r${r}.json"
      done
    done
  done
done
/usr/bin/python3 - "$tmp" "$THREADS" <<'PY'
import json, os, sys, datetime, statistics
d, threads = sys.argv[1], int(sys.argv[2])
cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")]
runs = {f[:-5]: json.load(open(os.path.join(d, f))) for f in sorted(os.listdir(d)) if f.endswith(".json")}
out = {"benchmark": "settle, wall kernel over the rows near a wall against every row",
       "machine": f"{cpu[0]}, {len(cpu)} logical cores", "openmp_threads": threads,
       "date": datetime.datetime.now().isoformat(timespec="seconds"),
       "command": f"bench/settle/run_wall_rows_ab.sh REPEATS {threads}", "runs": runs, "comparison": {}}
for n in (10000, 40000):
    for backend in ("serial", "openmp"):
        def rate(mode):
            return [r["particle_steps_per_s"] for k, r in runs.items() if k.startswith(f"n{n}_{backend}_{mode}_")]
        every, near = rate("all"), rate("near")
        rows = [r["wall_rows_last"] for k, r in runs.items() if k.startswith(f"n{n}_{backend}_near_")]
        out["comparison"][f"{n}_{backend}"] = {
            "every_row_particle_steps_per_s": every, "near_rows_particle_steps_per_s": near,
            "ratio_of_medians": statistics.median(near) / statistics.median(every),
            "rows_visited_last_list": rows, "n": n}
json.dump(out, sys.stdout, indent=1)
print()
PY
