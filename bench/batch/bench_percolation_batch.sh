#!/usr/bin/env bash
# Throughput of thesis-size vibrated percolation cases batched on one device (issue 9 §3): M cases of
# scenarios/percolation/vibrated_base.toml (N_D = 5000 + N0 = 500, d/D = 0.17, 4 s each in the thesis),
# their amplitude and frequency spread over A/D = 0.05-0.30 and f = 5-25 Hz (moderate cases: one case
# that blows up would stop its whole batch), run as one `sievelab batch` to t1 and, again, to t2. As in
# bench/percolation/bench_vibrated_bed.sh the difference is the cost of (t2 - t1) simulated seconds of the
# vibrated beds; a 4 s case costs W(t1) + (4 - t1) x that, so
#     cases per hour = M x 3600 / (W(t1) + (4 - t1) (W(t2) - W(t1)) / (t2 - t1)).
#   bench/batch/bench_percolation_batch.sh SIEVELAB_BINARY "M1 M2 ..." [t1 t2] > result.json
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=${1:?sievelab binary}
MS=${2:-"1 8 64 256"}
T1=${3:-0.75}
T2=${4:-1.05}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cases() {  # M cases on a stratified grid over the ranges (deterministic)
  python3 - "$1" <<'PY'
import sys
m = int(sys.argv[1]); D = 0.0117
for k in range(m):
    u = (k + 0.5) / m; v = ((k * 0.6180339887498949) % 1.0)
    a = (0.05 + 0.25 * u) * D; f = 5 + 20 * v
    print(f"walls.floor.vibration.amplitude={a:.6g} walls.floor.vibration.frequency={f:.6g} scene.seed={k + 1}")
PY
}
echo "["
first=1
for M in $MS; do
  cases "$M" > "$TMP/cases_$M.txt"
  for T in $T1 $T2; do
    start=$(date +%s.%N)
    "$BIN" batch "$ROOT/scenarios/percolation/vibrated_base.toml" --cases "$TMP/cases_$M.txt" --out "$TMP/b_${M}_$T" \
      --set scene.duration=$T --set output.snapshots=false --quiet 2> "$TMP/log_${M}_$T" || { cat "$TMP/log_${M}_$T" >&2; exit 1; }
    end=$(date +%s.%N)
    echo "$start $end" > "$TMP/time_${M}_$T"
  done
  [ $first = 1 ] || echo ","
  first=0
  python3 - "$TMP" "$M" "$T1" "$T2" <<'PY'
import json, sys, glob
tmp, m, t1, t2 = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
def one(t):
    s = json.load(open(f"{tmp}/b_{m}_{t:g}/case_0000/summary.json"))
    a, b = map(float, open(f"{tmp}/time_{m}_{t:g}").read().split())
    return s, b - a
s1, w1 = one(t1); s2, w2 = one(t2)
per_sim_s = (w2 - w1) / (t2 - t1)
case_s = w1 + (4.0 - t1) * per_sim_s
passed = [json.load(open(p))["fraction_passed"] for p in sorted(glob.glob(f"{tmp}/b_{m}_{t2:g}/case_*/summary.json"))]
print(json.dumps({"M": m, "particles": s2.get("batch", {}).get("scenes", 1) * 5500, "dt_s": s2["dt_s"],
                  "wall_s_t1": w1, "wall_s_t2": w2, "t1_s": t1, "t2_s": t2,
                  "batch_particle_steps_per_s_t2": s2.get("batch", {}).get("particle_steps_per_s", s2["particle_steps_per_s"]),
                  "wall_per_simulated_s_vibrated": per_sim_s, "projected_wall_s_per_batch_of_4s_cases": case_s,
                  "cases_per_hour": m * 3600.0 / case_s, "minutes_for_291_cases": 291 * case_s / m / 60.0,
                  "fraction_passed_at_t2_range": [min(passed), max(passed)]}))
PY
done
echo "]"
