#!/usr/bin/env bash
# Two variants of scene "settle" (bench_settle arguments A and B, e.g. "list=padded" and "list=compressed"),
# Serial and OpenMP, N = 10 000 (30 000 steps, settled) and 40 000 (10 000 steps), interleaved in one run on
# this machine (it is noisy: only ratios taken within one run count):
#   bench/settle/run_ab.sh "ARGS_A" "ARGS_B" [REPEATS] [THREADS] > bench/results/settle_NAME_DATE.json
# Needs build/ (scripts/setup.sh) and build-openmp/ (scripts/setup.sh --backend openmp --target bench_settle).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
A=${1?ARGS_A}
B=${2?ARGS_B}
REPEATS=${3:-2}
THREADS=${4:-2}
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
      for v in a b; do
        args=$A; [ "$v" = b ] && args=$B
        echo "[bench] N=$1 steps=$2 $backend '$args' repeat $r" >&2
        # shellcheck disable=SC2086
        "$exe" "$1" "$2" $args > "$tmp/n${1}_${backend}_${v}_r${r}.json"
      done
    done
  done
done
/usr/bin/python3 - "$tmp" "$THREADS" "$A" "$B" "$REPEATS" <<'PY'
import json, os, sys, datetime, statistics
d, threads, a, b, repeats = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")]
runs = {f[:-5]: json.load(open(os.path.join(d, f))) for f in sorted(os.listdir(d)) if f.endswith(".json")}
out = {"benchmark": f"settle, variant A ({a}) against variant B ({b})",
       "machine": f"{cpu[0]}, {len(cpu)} logical cores", "openmp_threads": threads,
       "date": datetime.datetime.now().isoformat(timespec="seconds"),
       "command": f"bench/settle/run_ab.sh '{a}' '{b}' {repeats} {threads}", "runs": runs, "comparison": {}}
for n in (10000, 40000):
    for backend in ("serial", "openmp"):
        def pick(v, key):
            return [r[key] for k, r in runs.items() if k.startswith(f"n{n}_{backend}_{v}_")]
        ra, rb = pick("a", "particle_steps_per_s"), pick("b", "particle_steps_per_s")
        out["comparison"][f"{n}_{backend}"] = {
            "a_particle_steps_per_s": ra, "b_particle_steps_per_s": rb,
            "b_over_a_ratio_of_medians": statistics.median(rb) / statistics.median(ra),
            "a_bytes_per_particle_arrays": pick("a", "bytes_per_particle_arrays"),
            "b_bytes_per_particle_arrays": pick("b", "bytes_per_particle_arrays"),
            "a_max_rss_mb": pick("a", "max_rss_mb"), "b_max_rss_mb": pick("b", "max_rss_mb"), "n": n}
json.dump(out, sys.stdout, indent=1)
print()
PY
