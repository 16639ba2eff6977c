#!/usr/bin/env bash
# Speed of the full-size vibrated percolation bed (issue 3 §4): scenarios/percolation/vibrated_fig3_2.toml
# (5000 + 500 particles, d/D = 0.17, A = 0.1 D, f = 15 Hz) run twice on the OpenMP build, to t1 = 0.75 s
# and t2 = 1.05 s; the difference is the wall time of 0.30 s of the vibrated bed with its fines (the pour
# and settling before is common to both). Prints JSON: wall time per simulated second and the projected
# cost of the thesis's 291-case dataset (Table 3-2 sizes, 4 s per case, time step ∝ d).
#   bench/percolation/bench_vibrated_bed.sh [threads] > bench/results/percolation_vibrated_bed_cpu.json
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
THREADS=${1:-$(nproc)}
BIN="$ROOT/build-openmp/cli/sievelab"
[ -x "$BIN" ] || { echo "build the OpenMP backend first: scripts/setup.sh --backend openmp" >&2; exit 1; }
export OMP_NUM_THREADS=$THREADS OMP_PROC_BIND=spread OMP_PLACES=threads
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
run() {
  "$BIN" run "$ROOT/scenarios/percolation/vibrated_fig3_2.toml" --out "$TMP/$1" --quiet --set scene.duration=$1 \
    --set output.snapshots=false >/dev/null 2>&1
  python3 -c "import json,sys; j=json.load(open('$TMP/$1/summary.json')); print(j['wall_time_s'], j['steps'], j['dt_s'], j['n_particles'])"
}
read -r W1 S1 DT N1 < <(run 0.75)
read -r W2 S2 DT2 N2 < <(run 1.05)
CPU=$(lscpu | sed -n 's/^Model name:\s*//p' | head -1)
python3 - "$W1" "$W2" "$S1" "$S2" "$DT" "$N2" "$THREADS" "$CPU" <<'PY'
import json, sys
w1, w2, s1, s2, dt, n = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])
threads, cpu = int(sys.argv[7]), sys.argv[8]
per_sim_s = (w2 - w1) / ((s2 - s1) * dt)
# Thesis Table 3-2: d/D from 0.043 to 0.256; the time step scales with d (same material), so a case at
# d/D = r costs (0.17 / r) times this one per simulated second. 291 cases spread evenly over the six sizes
# the thesis uses, 4 s of simulated time each.
ratios = [0.043, 0.085, 0.128, 0.171, 0.214, 0.256]
mean_factor = sum(0.17 / r for r in ratios) / len(ratios)
case_s = 4.0 * per_sim_s * mean_factor
print(json.dumps({
  "benchmark": "percolation vibrated bed (scenarios/percolation/vibrated_fig3_2.toml)",
  "machine": cpu, "threads": threads, "backend": "OpenMP",
  "particles": n, "dt_s": dt,
  "wall_s_to_t_0.75": w1, "wall_s_to_t_1.05": w2,
  "wall_s_per_simulated_s": per_sim_s,
  "particle_steps_per_s": n * (s2 - s1) / (w2 - w1),
  "projected_291_cases": {"assumption": "4 s simulated per case, d/D spread evenly over 0.043..0.256 (dt ∝ d)",
                          "mean_cost_factor_vs_d_0.17": mean_factor, "wall_s_per_case": case_s,
                          "wall_hours_total": 291 * case_s / 3600.0}
}, indent=2))
PY
