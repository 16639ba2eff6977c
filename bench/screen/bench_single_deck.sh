#!/usr/bin/env bash
# Speed of the full-size single-deck Feed-1 screen (issue 4 §5): scenarios/screen/single_deck.toml on the
# OpenMP build, run to t1 and stopped there with a checkpoint (--stop-after-steps), then resumed to t2 in
# a second process whose wall time is the cost of (t2 − t1) simulated seconds with the deck loaded (the
# hold-up levels off at about 8200 particles by 1.25 s, measured in the full run; defaults t1 = 1.5 s,
# t2 = 2.0 s). One process for the window, so the fill before it does not enter the difference. Prints
# JSON: simulated seconds per wall-clock hour, particles, particle-steps per second, and the projected
# cost of the thesis's 225-case dataset (Table 4-3) at 8 s per case.
#   bench/screen/bench_single_deck.sh [threads] [t1] [t2] > bench/results/screen_single_deck_cpu.json
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
THREADS=${1:-$(nproc)}
T1=${2:-1.5}
T2=${3:-2.0}
BIN="$ROOT/build-openmp/cli/sievelab"
[ -x "$BIN" ] || { echo "build the OpenMP backend first: scripts/setup.sh --backend openmp" >&2; exit 1; }
export OMP_NUM_THREADS=$THREADS OMP_PROC_BIND=spread OMP_PLACES=threads
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
SCENE="$ROOT/scenarios/screen/single_deck.toml"
SETS=(--set scene.duration=$T2 --set screen.window=0.25 --set output.snapshots=false)
DT=$( { "$BIN" run "$SCENE" --out "$TMP/probe" "${SETS[@]}" --stop-after-steps 1 2>&1 >/dev/null || true; } | sed -n 's/.*dt = \([0-9.e+-]*\) s.*/\1/p' | head -1)
N1=$(python3 -c "import math; print(int(math.ceil($T1 / $DT)))")
"$BIN" run "$SCENE" --out "$TMP/run" --quiet "${SETS[@]}" --stop-after-steps "$N1" >/dev/null 2>&1 || true
[ -f "$TMP/run/checkpoint.svl" ] || { echo "no checkpoint at t1" >&2; exit 1; }
S0=$(date +%s.%N)
"$BIN" run "$SCENE" --out "$TMP/run" --quiet "${SETS[@]}" --resume >/dev/null 2>&1
S1=$(date +%s.%N)
read -r STEPS N2 HOLD < <(python3 -c "
import json; j=json.load(open('$TMP/run/summary.json'))
print(j['steps'], j['n_particles'], sum(sum(s['holdup']) for s in j['segments']))")
CPU=$(lscpu | sed -n 's/^Model name:\s*//p' | head -1)
python3 - "$S0" "$S1" "$N1" "$STEPS" "$DT" "$N2" "$HOLD" "$THREADS" "$CPU" "$T1" "$T2" <<'PY'
import json, sys
s0, s1, n1, steps, dt = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
n, hold, threads, cpu, t1, t2 = int(sys.argv[6]), float(sys.argv[7]), int(sys.argv[8]), sys.argv[9], float(sys.argv[10]), float(sys.argv[11])
wall = s1 - s0
per_sim_s = wall / ((steps - n1) * dt)
case_s = 8.0 * per_sim_s  # a case: 8 s simulated (the scene's duration); the fill is cheaper, so an upper bound
print(json.dumps({
  "benchmark": "single-deck screen, Feed-1, A = 2 mm, f = 30 Hz, theta = 11 deg (scenarios/screen/single_deck.toml)",
  "machine": cpu, "threads": threads, "backend": "OpenMP",
  "window_s": [t1, t2], "steps_in_window": steps - n1, "dt_s": dt,
  "particles_in_system_at_t2": n, "particles_on_deck_mean_in_window": hold,
  "wall_s_window": wall, "wall_s_per_simulated_s": per_sim_s, "simulated_s_per_wall_hour": 3600.0 / per_sim_s,
  "particle_steps_per_s": n * (steps - n1) / wall,
  "projected_225_cases": {"assumption": "8 s simulated per case at this loaded-deck cost (an upper bound: the deck fills during the first second)",
                          "wall_s_per_case": case_s, "wall_hours_total": 225 * case_s / 3600.0}
}, indent=2))
PY
