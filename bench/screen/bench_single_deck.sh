#!/usr/bin/env bash
# Speed of the full-size single-deck Feed-1 screen (issue 4 §5): scenarios/screen/single_deck.toml run on
# the OpenMP build to t1 and to t2 (defaults 2.0 and 2.5 s; the hold-up on the deck levels off at about
# 8200 particles by 1.25 s, measured in the full run); the
# difference of the wall times is the cost of (t2 − t1) simulated seconds at steady state. Prints JSON:
# simulated seconds per wall-clock hour, particles in the system, and the projected cost of the thesis's
# 225-case dataset (Table 4-3; the thesis's runs are taken as 8 s each, this scene's duration).
#   bench/screen/bench_single_deck.sh [threads] [t1] [t2] > bench/results/screen_single_deck_cpu.json
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
THREADS=${1:-$(nproc)}
T1=${2:-2.0}
T2=${3:-2.5}
BIN="$ROOT/build-openmp/cli/sievelab"
[ -x "$BIN" ] || { echo "build the OpenMP backend first: scripts/setup.sh --backend openmp" >&2; exit 1; }
export OMP_NUM_THREADS=$THREADS OMP_PROC_BIND=spread OMP_PLACES=threads
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
run() {
  "$BIN" run "$ROOT/scenarios/screen/single_deck.toml" --out "$TMP/$1" --quiet --set scene.duration=$1 \
    --set screen.window=0.5 --set output.snapshots=false >/dev/null 2>&1
  python3 -c "
import json; j=json.load(open('$TMP/$1/summary.json'))
print(j['wall_time_s'], j['steps'], j['dt_s'], j['n_particles'], sum(sum(s['holdup']) for s in j['segments']))"
}
read -r W1 S1 DT N1 H1 < <(run "$T1")
read -r W2 S2 DT2 N2 H2 < <(run "$T2")
CPU=$(lscpu | sed -n 's/^Model name:\s*//p' | head -1)
python3 - "$W1" "$W2" "$S1" "$S2" "$DT" "$N1" "$N2" "$H2" "$THREADS" "$CPU" "$T1" "$T2" <<'PY'
import json, sys
w1, w2, s1, s2, dt = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
n1, n2, hold, threads, cpu, t1, t2 = int(sys.argv[6]), int(sys.argv[7]), float(sys.argv[8]), int(sys.argv[9]), sys.argv[10], sys.argv[11], sys.argv[12]
per_sim_s = (w2 - w1) / ((s2 - s1) * dt)
case_s = 8.0 * per_sim_s  # a case: 8 s simulated (the scene's duration); the fill is cheaper, so this is an upper bound
print(json.dumps({
  "benchmark": "single-deck screen, Feed-1, A = 2 mm, f = 30 Hz, theta = 11 deg (scenarios/screen/single_deck.toml)",
  "machine": cpu, "threads": threads, "backend": "OpenMP",
  "window_s": [float(t1), float(t2)], "particles_in_system": [n1, n2], "particles_on_deck_mean_last_0.5_s": hold,
  "dt_s": dt, "wall_s_to_t1": w1, "wall_s_to_t2": w2,
  "wall_s_per_simulated_s": per_sim_s, "simulated_s_per_wall_hour": 3600.0 / per_sim_s,
  "particle_steps_per_s": 0.5 * (n1 + n2) * (s2 - s1) / (w2 - w1),
  "projected_225_cases": {"assumption": "8 s simulated per case at this steady-state cost (an upper bound: the deck fills during the first seconds)",
                          "wall_s_per_case": case_s, "wall_hours_total": 225 * case_s / 3600.0}
}, indent=2))
PY
